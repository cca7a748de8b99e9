#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Payload bytes of five typical answers, before and after the v1 wire
(issue 13): JSON, CSV, and both gzipped (gzip -6, as zlib level 6).

    /usr/bin/python3 bench/api_payload.py OLD_BUCKLE NEW_BUCKLE

OLD_BUCKLE is the CLI of the tree before v1 (085235f), NEW_BUCKLE this
one's; the CLI prints the daemon's very bodies.  Prints a Markdown table."""
import gzip
import subprocess
import sys

ROWS = [  # label, words before v1, words in v1, has CSV
    ("alpha beta=2", ["alpha", "beta=2"], ["alpha", "beta=2"], False),
    ("profile, 2001 points", ["profile", "type=II", "beta=2", "xi_max=10", "n=2001"],
     ["profile", "type=II", "beta=2", "xi_max=10", "n=2001"], True),
    ("bulk, 200 taus", ["bulk", "spectrum=flat", "N=1e20", "n=200"],
     ["bulk", "spectrum=flat", "n_max=1e20", "n=200"], True),
    ("tension, 201 points", ["tension", "spectrum=thermal", "lp=1", "L=10", "tau=1"],
     ["tension", "spectrum=thermal", "lp=1", "L=10", "tau=1"], True),
    ("scene (actin)", ["scene", "docs/scene-actin.json"], ["scene", "docs/scene-actin.json"], False),
]


def body(cli, words):
    p = subprocess.run([cli] + words, capture_output=True, check=True)
    return p.stdout


def gz(b):
    return len(gzip.compress(b, compresslevel=6, mtime=0))


def main():
    old, new = sys.argv[1], sys.argv[2]
    print("| answer | JSON before | JSON v1 | change | JSON gzip before | JSON gzip v1 | CSV before | CSV v1 | CSV gzip before | CSV gzip v1 |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for label, wo, wn, csv in ROWS:
        jo, jn = body(old, wo), body(new, wn)
        cells = [label, len(jo), len(jn), "%+.1f %%" % (100.0 * (len(jn) - len(jo)) / len(jo)), gz(jo), gz(jn)]
        if csv:
            co, cn = body(old, wo + ["format=csv"]), body(new, wn + ["format=csv"])
            cells += [len(co), len(cn), gz(co), gz(cn)]
        else:
            cells += ["–"] * 4
        print("| " + " | ".join(str(c) for c in cells) + " |")


if __name__ == "__main__":
    main()
