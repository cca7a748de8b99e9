#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Counts the lines of every C function in src/ and fails over a limit.

A function is a brace block at file scope whose header ends in ')'
(a definition, not a struct, enum or initialiser). Its length runs from
the line of its name to the line of its closing brace. Comments, strings
and preprocessor lines are blanked before the braces are matched.

usage: function_lengths.py SRC_DIR [--limit N] [--selftest]
--selftest first checks the counter itself on made-up files: a function
of limit + 1 lines (with braces in strings, comments and a struct before
it) must fail, one of limit lines must pass.
Prints the longest five functions; exits 1 if a function is over the
limit and is not a known exception below.  A known exception that is
gone or shortened is reported (NOTE) so that it can be struck off.
"""
import os
import re
import sys

LIMIT = 100

# Functions over the limit that another issue will split, each entry
# naming that issue: (path relative to SRC_DIR, function name): issue.
# None today (issue 12 split the last one, api_scene.c parse); a new long
# function fails the test.
KNOWN = {}


def blank(text):
    """Replaces comments, string/char literals and preprocessor lines by
    spaces, keeping newlines so that line numbers stay right."""
    out = []
    i, n = 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c in ' \t':
            out.append(c)
            i += 1
            continue
        if line_start and c == '#':
            # a directive, with its backslash continuations
            while i < n and text[i] != '\n':
                if text[i] == '\\' and i + 1 < n and text[i + 1] == '\n':
                    out.append(' \n')
                    i += 2
                    continue
                out.append(' ')
                i += 1
            continue
        line_start = False
        if text.startswith('/*', i):
            j = text.find('*/', i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r'[^\n]', ' ', text[i:j]))
            i = j
        elif text.startswith('//', i):
            j = text.find('\n', i)
            j = n if j < 0 else j
            out.append(' ' * (j - i))
            i = j
        elif c in '"\'':
            j = i + 1
            while j < n and text[j] != c and text[j] != '\n':
                j += 2 if text[j] == '\\' else 1
            j = min(j + 1, n)
            out.append(re.sub(r'[^\n]', ' ', text[i:j]))
            i = j
        else:
            out.append(c)
            if c == '\n':
                line_start = True
            i += 1
    return ''.join(out)


def functions(path):
    """Yields (name, first line, line count) for each function in path."""
    with open(path, encoding='utf-8', errors='replace') as f:
        text = blank(f.read())
    depth = 0
    header_start = 0          # offset after the last file-scope ';' or '}'
    for m in re.finditer(r'[{};]', text):
        c, pos = m.group(), m.start()
        if c == '{':
            if depth == 0:
                head = text[header_start:pos]
                name = re.search(r'(\w+)\s*\([^()]*(?:\([^()]*\)[^()]*)*\)'
                                 r'[\s\w()]*$', head)
                open_pos = pos
                open_name = name.group(1) if name and \
                    re.search(r'\)\s*$', head) and '=' not in head else None
                name_pos = header_start + name.start(1) if name else pos
            depth += 1
        elif c == '}':
            depth -= 1
            if depth == 0:
                if open_name:
                    first = text.count('\n', 0, name_pos) + 1
                    last = text.count('\n', 0, pos) + 1
                    yield open_name, first, last - first + 1
                header_start = pos + 1
        elif depth == 0:
            header_start = pos + 1


def selftest(limit):
    """The counter on a made-up file: limit lines pass, limit + 1 fail."""
    import tempfile
    ok = True
    for n, want in ((limit, 0), (limit + 1, 1)):
        with tempfile.TemporaryDirectory() as d:
            body = ''.join('    x += %d; /* { */\n' % i for i in range(n - 3))
            with open(os.path.join(d, 'f.c'), 'w') as f:
                f.write('struct s { int a; };\nstatic const char *t = "{";\n'
                        '#define M(x) { x }\n'
                        'static int\nlong_one(int x)\n{\n' + body +
                        '    return x; }\n')
            rows = [r for r in functions(os.path.join(d, 'f.c'))]
            got = 1 if rows and rows[0][2] > limit else 0
            if len(rows) != 1 or rows[0][0] != 'long_one' or got != want:
                print('FAIL: selftest with %d lines: counted %r' % (n, rows))
                ok = False
    print('selftest: %s' % ('ok' if ok else 'FAILED'))
    return ok


def main(argv):
    src = argv[1]
    limit = int(argv[argv.index('--limit') + 1]) if '--limit' in argv \
        else LIMIT
    if '--selftest' in argv and not selftest(limit):
        return 1
    rows = []
    for root, _, files in os.walk(src):
        for fn in files:
            if fn.endswith(('.c', '.h')):
                p = os.path.join(root, fn)
                rel = os.path.relpath(p, src)
                for name, first, count in functions(p):
                    rows.append((count, rel, first, name))
    rows.sort(reverse=True)
    print('longest functions in %s (limit %d lines):' % (src, limit))
    for count, rel, first, name in rows[:5]:
        note = KNOWN.get((rel, name))
        print('  %4d  %s:%d  %s%s' % (count, rel, first, name,
              '  (known: issue %s)' % note if note else ''))
    bad = 0
    for count, rel, first, name in rows:
        if count > limit and (rel, name) not in KNOWN:
            print('FAIL: %s:%d %s has %d lines (over %d)'
                  % (rel, first, name, count, limit))
            bad += 1
    found = {(rel, name): count for count, rel, _, name in rows}
    for key, issue in sorted(KNOWN.items()):
        if key not in found:
            print('NOTE: known exception %s %s (issue %s) not found: '
                  'strike it off the list' % (key[0], key[1], issue))
        elif found[key] <= limit:
            print('NOTE: known exception %s %s (issue %s) has %d lines '
                  'now: strike it off the list'
                  % (key[0], key[1], issue, found[key]))
    print('%d functions counted, %d over %d lines'
          % (len(rows), sum(1 for r in rows if r[0] > limit), limit))
    return 1 if bad else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
