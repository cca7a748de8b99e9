#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Payload bytes of five typical answers, before and after the v1 wire
(issue 13): JSON, CSV, and both gzipped (gzip -6, as zlib level 6), and
the wrk throughput of cached answers with and without gzip.

    /usr/bin/python3 bench/api_payload.py OLD_BUCKLE NEW_BUCKLE [BUCKLED]

OLD_BUCKLE is the CLI of the tree before v1 (085235f), NEW_BUCKLE this
one's; the CLI prints the daemon's very bodies.  With BUCKLED (this tree's
daemon) it also starts that daemon on 127.0.0.1 (port 0, no access log),
fills its cache with three answers, reads the bytes it sends for each
without and with `Accept-Encoding: gzip`, and runs wrk against each,
identity and gzip alternating, REPS times (env: REPS=3, DURATION=5 s,
CONNS=4, THREADS=1): the median requests/s of each, and the daemon's
CPU time per request (/proc/PID/stat over the run: less sensitive to what
else the machine runs than requests/s).  Prints Markdown
tables and the load average (uptime) before and after; not a test."""
import gzip
import os
import re
import statistics
import subprocess
import sys
import urllib.request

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


WRK_TARGETS = [  # label, target: cached answers of three sizes
    ("`/v1/alpha?beta=2`", "/v1/alpha?beta=2"),
    ("`/v1/tension … n=201`", "/v1/tension?spectrum=thermal&lp=1&L=10&tau=1&n=201"),
    ("`/v1/profile … n=2001`", "/v1/profile?type=II&beta=2&xi_max=10&n=2001"),
]
GZIP = {"Accept-Encoding": "gzip"}


def fetch(base, target, headers):
    """(status, headers, raw body bytes as sent) of one GET to loopback"""
    req = urllib.request.Request(base + target, headers=headers)
    with urllib.request.urlopen(req, timeout=60) as r:
        return r.status, r.headers, r.read()


def wrk(url, headers, duration, conns, threads):
    args = ["wrk", "-t%d" % threads, "-c%d" % conns, "-d%ds" % duration]
    for k, v in headers.items():
        args += ["-H", "%s: %s" % (k, v)]
    out = subprocess.run(args + [url], capture_output=True, text=True, check=True).stdout
    m = re.search(r"^Requests/sec:\s+([0-9.]+)", out, re.M)
    n = re.search(r"^\s*(\d+) requests in", out, re.M)
    bad = re.search(r"Non-2xx or 3xx responses: (\d+)", out)
    if m is None or n is None or bad:
        raise SystemExit("api_payload: wrk failed on %s:\n%s" % (url, out))
    return float(m.group(1)), int(n.group(1))


def cpu_seconds(pid):
    """user + system CPU time of a process so far (/proc/PID/stat)"""
    with open("/proc/%d/stat" % pid) as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def measured(d, url, headers, duration, conns, threads):
    """(requests/s, the daemon's CPU microseconds per request) of one wrk run"""
    c0 = cpu_seconds(d.pid)
    rps, n = wrk(url, headers, duration, conns, threads)
    return rps, 1e6 * (cpu_seconds(d.pid) - c0) / n


def uptime():
    return subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()


def start(buckled):
    d = subprocess.Popen([buckled, "--bind", "127.0.0.1", "--port", "0", "--no-access-log"],
                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    for _ in range(100):  # the first lines of stdout; bounded
        line = d.stdout.readline()
        m = re.search(r"listening on 127\.0\.0\.1:(\d+)", line)
        if m:
            return d, "http://127.0.0.1:" + m.group(1)
    d.kill()
    raise SystemExit("api_payload: buckled did not start")


def wrk_table(buckled):
    reps = int(os.environ.get("REPS", "3"))
    duration = int(os.environ.get("DURATION", "5"))
    conns = int(os.environ.get("CONNS", "4"))
    threads = int(os.environ.get("THREADS", "1"))
    d, base = start(buckled)
    try:
        print()
        print("wrk -t%d -c%d -d%ds, %d runs each, identity and gzip alternating; %d cores" %
              (threads, conns, duration, reps, os.cpu_count()))
        print("before: " + uptime())
        print()
        print("| cached answer | identity bytes | gzip bytes | identity req/s, median (min–max) | gzip req/s | gzip/identity (medians) | daemon CPU µs/request, identity | gzip |")
        print("|---|---:|---:|---:|---:|---:|---:|---:|")
        for label, target in WRK_TARGETS:
            fetch(base, target, {})  # computes and stores
            st, hi, bi = fetch(base, target, {})
            sg, hg, bg = fetch(base, target, GZIP)
            if not (st == sg == 200 and "hit" in hi.get("Cache-Status", "") and
                    hg.get("Content-Encoding") == "gzip" and
                    gzip.decompress(bg) == bi):
                raise SystemExit("api_payload: %s is not a cached answer in both encodings" % target)
            ri, rg = [], []
            for _ in range(reps):
                ri.append(measured(d, base + target, {}, duration, conns, threads))
                rg.append(measured(d, base + target, GZIP, duration, conns, threads))
            med = lambda r, k: statistics.median(x[k] for x in r)
            span = lambda r: "%.0f (%.0f–%.0f)" % (med(r, 0), min(x[0] for x in r), max(x[0] for x in r))
            print("| %s | %d | %d | %s | %s | %.2f | %.0f | %.0f |" %
                  (label, len(bi), len(bg), span(ri), span(rg), med(rg, 0) / med(ri, 0), med(ri, 1), med(rg, 1)))
        print()
        print("after: " + uptime())
    finally:
        d.terminate()
        d.wait(timeout=40)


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
    if len(sys.argv) > 3:
        wrk_table(sys.argv[3])


if __name__ == "__main__":
    main()
