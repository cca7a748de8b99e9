#!/usr/bin/env python3
"""Regenerate the example bodies in openapi.yaml from the CLI.

    /usr/bin/python3 docs/openapi_examples.py [BUILD_DIR]      (default: build)

Each example below names the operation's example key, the words of the
`buckle` command that makes its body, and where the block sits.  The value
of the example is replaced by the command's JSON output, written as YAML:
one top-level key per line, each value in JSON (flow) form, which is YAML.
Request examples of POST /scene and /simulate are the docs/scene-*.json and
docs/simulate-*.json files themselves.
"""
import json
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# (anchor line that opens the example, CLI words or a file, indent of the value's lines)
EXAMPLES = [
    ("              actin:\n", ("file", "docs/scene-actin.json"), 18),
    ("              microtubule:\n", ("file", "docs/scene-microtubule.json"), 18),
    ("              hinged:\n", ("file", "docs/simulate-hinged.json"), 18),
    ("              free:\n", ("file", "docs/simulate-free.json"), 18),
    ("            thermal:\n", ("cli", ["tension", "spectrum=thermal", "lp=1", "L=10", "tau=1", "n=5"]), 16),
    ("            actin:\n", ("cli", ["scene", "docs/scene-actin.json"]), 16),
    ("            microtubule:\n", ("cli", ["scene", "docs/scene-microtubule.json"]), 16),
    ("            hinged:\n", ("cli", ["simulate", "docs/simulate-hinged.json"]), 16),
]


def body(kind, arg, build):
    if kind == "file":
        with open(os.path.join(ROOT, arg)) as f:
            return json.load(f)
    out = subprocess.run([os.path.join(build, "src", "cli", "buckle")] + arg, cwd=ROOT,
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def flow(v):
    """JSON text of v in which every float has a decimal point (YAML 1.1
    readers such as PyYAML take 1e-05 for a string)."""
    if isinstance(v, bool) or v is None or isinstance(v, int):
        return json.dumps(v)
    if isinstance(v, float):
        r = repr(v)
        if "e" in r and "." not in r:
            m, e = r.split("e")
            r = m + ".0e" + e
        return r
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)
    if isinstance(v, list):
        return "[" + ", ".join(flow(x) for x in v) + "]"
    return "{" + ", ".join("%s: %s" % (json.dumps(k), flow(x)) for k, x in v.items()) + "}"


def as_yaml(obj, indent):
    pad = " " * indent
    return "".join("%s%s: %s\n" % (pad, k, flow(v)) for k, v in obj.items())


def replace(text, anchor, start_at, value_indent, new_block):
    """Replace the block under the first 'value:' after the anchor found
    from start_at; return the text and where the block ends."""
    i = text.index("\n" + anchor, start_at)
    vline = "\n" + " " * (value_indent - 2) + "value:\n"
    j = text.index(vline, i)
    k = j + len(vline)
    lines = text[k:].split("\n")
    n = 0
    for line in lines:
        if line.strip() and (len(line) - len(line.lstrip())) < value_indent:
            break
        n += 1
    end = k + len("\n".join(lines[:n])) + (1 if n else 0)
    return text[:k] + new_block + text[end:], k + len(new_block) - 1


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build")
    path = os.path.join(ROOT, "openapi.yaml")
    with open(path) as f:
        text = f.read()
    pos = 0
    for anchor, (kind, arg), indent in EXAMPLES:
        new = as_yaml(body(kind, arg, build), indent)
        text, pos = replace(text, anchor, pos, indent, new)
    # the CSV example of /tension
    csv = subprocess.run([os.path.join(build, "src", "cli", "buckle"), "tension",
                          "spectrum=thermal", "lp=1", "L=10", "tau=1", "n=5", "format=csv"],
                         cwd=ROOT, check=True, capture_output=True, text=True).stdout
    m = re.search(r"(          schema: \{\$ref: '#/components/schemas/TensionCsv'\}\n"
                  r"          example: \|\n)((?:              .*\n)+)", text)
    if m:
        block = "".join("              %s\n" % line for line in csv.strip().split("\n"))
        text = text[:m.start(2)] + block + text[m.end(2):]
    with open(path, "w") as f:
        f.write(text)


if __name__ == "__main__":
    main()
