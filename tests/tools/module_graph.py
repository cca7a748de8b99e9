#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Checks the module boundaries of src/core (docs/ARCHITECTURE.md).

usage: module_graph.py SRC_CORE DOC [--objects MODULE=OBJ,OBJ,...]...
                       [--compile CC MODULE=INCDIR,INCDIR,...]... [--selftest]

1. Includes.  In src/core/M/, a quoted include is either a public header
   ("buckle/...") or a header of M's own folder or of numeric/ (the shared
   one); anything else (another module's private header, a path with '/')
   fails, naming the file and line.
2. The table of DOC: every folder of src/core is a row, no row without a
   folder; its last column lists the modules the module may use.
3. With --objects (the modules' object files, as CMake builds them): the
   link graph from nm (module M uses N if an object of M needs a symbol an
   object of N defines).  Every edge must be allowed by DOC, and the graph
   between modules and the one between object files must be acyclic (the
   cycle is printed).
4. With --compile: for every module M and every private header H of
   another module, "#include H" compiled with M's own include directories
   (those of the CMake target) must fail with "No such file"; M's own
   headers and numeric/'s must compile.  This is the build itself refusing
   the include, not this script's reading of it.
--selftest first runs the checks on a made-up tree with a forbidden
include, an undeclared use, a cycle and a too-wide include path, and
fails unless all four are found.  Prints the module graph, lowest layer first.
"""
import concurrent.futures
import os
import re
import subprocess
import sys
import tempfile

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
ROW = re.compile(r'^\|\s*`([a-z_]+)/?`\s*\|.*\|\s*([^|]*)\|\s*$')
NAME = re.compile(r'`([a-z_]+)/?`')
SHARED = 'numeric'

# File cycles inside a module that another issue's owner is to break; each
# is a set of module/file names whose mutual edges are not counted.  A new
# cycle fails the test; a listed one that is gone is reported (NOTE).
KNOWN_FILE_CYCLES = [
    {'sim/sim_step', 'sim/sim_ark', 'sim/sim_extrap'},  # issue 16: the two integrators
                                                         # and the step driver
]


def modules_of(src):
    return sorted(d for d in os.listdir(src) if os.path.isdir(os.path.join(src, d)))


def check_includes(src):
    """Rule 1: list of error strings."""
    errs = []
    mods = modules_of(src)
    owner = {}
    for m in mods:
        for f in os.listdir(os.path.join(src, m)):
            if f.endswith('.h'):
                owner.setdefault(f, m)
    for m in mods:
        for f in sorted(os.listdir(os.path.join(src, m))):
            if not f.endswith(('.c', '.h')):
                continue
            path = os.path.join(src, m, f)
            for no, line in enumerate(open(path, encoding='utf-8'), 1):
                mt = INCLUDE.match(line)
                if not mt:
                    continue
                inc = mt.group(1)
                if inc.startswith('buckle/'):
                    continue
                where = '%s/%s:%d' % (m, f, no)
                if '/' in inc:
                    errs.append('%s: includes "%s": a path into another folder' % (where, inc))
                elif os.path.exists(os.path.join(src, m, inc)) or \
                        os.path.exists(os.path.join(src, SHARED, inc)):
                    continue
                elif inc in owner:
                    errs.append('%s: includes %s, private to %s/' % (where, inc, owner[inc]))
                else:
                    errs.append('%s: includes "%s", which is no header of src/core' % (where, inc))
    return errs


def read_doc(doc):
    """Rule 2's table: {module: set of modules it may use}."""
    allowed = {}
    for line in open(doc, encoding='utf-8'):
        mt = ROW.match(line)
        if mt:
            allowed[mt.group(1)] = set(NAME.findall(mt.group(2)))
    return allowed


def check_doc(src, allowed):
    mods = set(modules_of(src))
    errs = ['module %s/ has no row in the table' % m for m in sorted(mods - set(allowed))]
    errs += ['the table lists %s, which is no folder of src/core' % m
             for m in sorted(set(allowed) - mods)]
    for m, uses in sorted(allowed.items()):
        errs += ['%s may use %s, which is no module' % (m, u) for u in sorted(uses - mods)]
    return errs


def nm_symbols(obj):
    out = subprocess.run(['nm', obj], capture_output=True, text=True, check=True).stdout
    defined, undefined = set(), set()
    for line in out.splitlines():
        p = line.split()
        if len(p) == 3 and p[1] in 'TDRBCGSV':
            defined.add(p[2])
        elif len(p) == 2 and p[0] == 'U':
            undefined.add(p[1])
    return defined, undefined


def link_graph(objects):
    """objects: {module: [paths]} -> (module edges, object edges)."""
    syms = {}
    owner = {}
    for m, objs in objects.items():
        for o in objs:
            d, u = nm_symbols(o)
            key = (m, os.path.basename(o).split('.')[0])
            syms[key] = u
            for s in d:
                owner[s] = key
    medges, oedges = {}, {}
    for key, und in syms.items():
        for s in und:
            if s in owner and owner[s] != key:
                oedges.setdefault(key, set()).add(owner[s])
                if owner[s][0] != key[0]:
                    medges.setdefault(key[0], set()).add(owner[s][0])
    return medges, oedges


def find_cycle(edges):
    """A cycle of the directed graph as a list of nodes, or None."""
    state = {}
    stack = []

    def visit(n):
        state[n] = 1
        stack.append(n)
        for v in sorted(edges.get(n, ())):
            if state.get(v) == 1:
                return stack[stack.index(v):] + [v]
            if v not in state:
                c = visit(v)
                if c:
                    return c
        stack.pop()
        state[n] = 2
        return None

    for n in sorted(edges):
        if n not in state:
            c = visit(n)
            if c:
                return c
    return None


def check_links(allowed, objects, known=KNOWN_FILE_CYCLES):
    medges, oedges = link_graph(objects)
    errs = []
    for m, uses in sorted(medges.items()):
        for u in sorted(uses - allowed.get(m, set())):
            errs.append('%s uses %s (link), which docs/ARCHITECTURE.md does not allow' % (m, u))
    c = find_cycle(medges)
    if c:
        errs.append('module cycle: ' + ' -> '.join(c))
    for group in known:
        keys = {tuple(g.split('/')) for g in group}
        inner = {k: oedges.get(k, set()) & keys for k in keys}
        if find_cycle(inner):
            print('NOTE: known file cycle %s (to be broken by its owner)' % ', '.join(sorted(group)))
        else:
            print('NOTE: known file cycle %s is gone: strike it off' % ', '.join(sorted(group)))
        for k in keys:
            oedges[k] = oedges.get(k, set()) - keys
    c = find_cycle(oedges)
    if c:
        errs.append('file cycle: ' + ' -> '.join('%s/%s' % k for k in c))
    return errs, medges


def layers(mods, edges):
    """Modules by layer: a module's layer is one above its highest use."""
    level = {}

    def lv(m):
        if m not in level:
            level[m] = 0
            level[m] = 1 + max((lv(u) for u in edges.get(m, ())), default=-1)
        return level[m]

    for m in mods:
        lv(m)
    return sorted(mods, key=lambda m: (level[m], m)), level


def check_compile(src, cc, incdirs):
    """Rule 4: {module: [include dirs of its target]}."""
    errs = []
    mods = modules_of(src)
    headers = {m: sorted(f for f in os.listdir(os.path.join(src, m)) if f.endswith('.h'))
               for m in mods}
    jobs = [(m, n, h) for m in sorted(incdirs) for n in mods for h in headers[n]]
    with tempfile.TemporaryDirectory() as tmp:

        def probe(job):
            m, n, h = job
            path = os.path.join(tmp, '%s__%s.c' % (m, h))
            with open(path, 'w') as f:
                f.write('#include "%s"\nint bk_probe_unused;\n' % h)
            flags = ['-I' + d for d in incdirs[m] if d]
            return subprocess.run([cc, '-fsyntax-only', '-std=c11', '-D_POSIX_C_SOURCE=200809L']
                                  + flags + [path], capture_output=True, text=True)

        with concurrent.futures.ThreadPoolExecutor(max_workers=4) as pool:
            results = list(pool.map(probe, jobs))
    for (m, n, h), p in zip(jobs, results):
        visible = n in (m, SHARED)
        if visible and p.returncode != 0:
            errs.append('%s cannot include its own or a shared header %s/%s:\n%s'
                        % (m, n, h, p.stderr))
        # gcc: "No such file or directory"; clang: "file not found"
        missing = 'No such file' in p.stderr or 'file not found' in p.stderr
        if not visible and (p.returncode == 0 or not missing):
            errs.append('%s can include %s/%s, private to %s (%s)'
                        % (m, n, h, n, 'compiled' if p.returncode == 0 else p.stderr.strip()))
    return errs, len(jobs)


def selftest(cc):
    with tempfile.TemporaryDirectory() as tmp:
        src = os.path.join(tmp, 'core')
        files = {
            'numeric/shared.h': '',
            'a/a_private.h': '',
            'a/a.c': '#include "a_private.h"\n#include "shared.h"\nvoid a(void); void b(void);\n'
                     'void a(void) { b(); }\n',
            'b/b.c': '#include "a_private.h"\nvoid a(void); void b(void);\n'
                     'void b(void) { a(); }\n',
            'numeric/n.c': 'int n;\n',
        }
        for name, text in files.items():
            os.makedirs(os.path.dirname(os.path.join(src, name)), exist_ok=True)
            with open(os.path.join(src, name), 'w') as f:
                f.write(text)
        doc = os.path.join(tmp, 'doc.md')
        with open(doc, 'w') as f:
            f.write('| `a` | x | `b` |\n| `b` | x | — |\n| `numeric` | x | — |\n')
        inc = check_includes(src)
        assert any('b/b.c:1: includes a_private.h, private to a/' in e for e in inc), inc
        assert len(inc) == 1, inc
        objs = {}
        for m in ('a', 'b'):
            o = os.path.join(tmp, m + '.o')
            subprocess.run([cc, '-c', '-I' + os.path.join(src, 'a'),
                            '-I' + os.path.join(src, 'numeric'),
                            os.path.join(src, m, m + '.c'), '-o', o], check=True)
            objs[m] = [o]
        errs, _ = check_links(read_doc(doc), objs, known=[])
        assert any('b uses a (link)' in e for e in errs), errs
        assert any(e.startswith('module cycle: ') for e in errs), errs
        assert any(e.startswith('file cycle: ') for e in errs), errs
        assert not any('a uses b' in e for e in errs), errs
        d = {m: os.path.join(src, m) for m in ('a', 'b', 'numeric')}
        errs, _ = check_compile(src, cc, {'a': [d['a'], d['numeric']],
                                          'b': [d['b'], d['numeric']]})
        assert not errs, errs
        errs, _ = check_compile(src, cc, {'b': [d['b'], d['numeric'], d['a']]})
        assert errs and 'b can include a/a_private.h' in errs[0], errs
    print('selftest: a private include, an undeclared use, a cycle and an include path '
          'that shows another module\'s folder are found')


def main(argv):
    args = argv[1:]
    if len(args) < 2:
        print(__doc__)
        return 2
    src, doc = args[0], args[1]
    objects, incdirs, cc = {}, {}, None
    i = 2
    test = False
    while i < len(args):
        if args[i] == '--objects':
            m, _, lst = args[i + 1].partition('=')
            objects[m] = [o for o in lst.split(',') if o]
            i += 2
        elif args[i] == '--compile':
            cc = args[i + 1]
            m, _, lst = args[i + 2].partition('=')
            incdirs[m] = [d for d in lst.split(',') if d]
            i += 3
        elif args[i] == '--selftest':
            test = True
            i += 1
        else:
            print('unknown argument', args[i])
            return 2
    if test:
        selftest(cc or 'cc')
    allowed = read_doc(doc)
    errs = check_includes(src) + check_doc(src, allowed)
    medges = {}
    if objects:
        e, medges = check_links(allowed, objects)
        errs += e
    if incdirs:
        e, probes = check_compile(src, cc, incdirs)
        errs += e
        print('%d include probes compiled: each module sees only its own and numeric/\'s '
              'headers' % probes)
    mods = modules_of(src)
    order, level = layers(mods, medges if objects else allowed)
    print('modules (layer: uses%s):' % (', from nm' if objects else ', as documented'))
    for m in order:
        uses = sorted((medges if objects else allowed).get(m, ()))
        print('  %d %-14s %s' % (level[m], m, ', '.join(uses) or '-'))
    for e in errs:
        print('FAIL:', e)
    return 1 if errs else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
