#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The cache tier's key (issue 15, item 7), loopback only, bounded.

nginx (Debian's package) runs deploy/nginx/buckle.conf (ports and paths
rewritten by fault.nginx_conf) in front of buckled replicas.  The key of
nginx's cache is the daemon's normalised request, asked of a replica by
auth_request (GET /cache-key/PATH?QUERY -> Buckle-Cache-Key) and cached by
the raw target.  Asserted:

 1. equivalent spellings (reordered keys, 2 / 2.0 / 2e0 / %32, defaults
    written out): per group the first request is a MISS and every other,
    in two rounds over all spellings, a HIT; every body byte-identical to
    the CLI's for the first spelling, one ETag; one request of the group
    reached a replica (their access logs), which were asked one key per raw
    spelling (none in the second round: the keys are cached too); with
    Accept-Encoding: gzip the gzip variant (Vary) is one MISS then HITs
    and inflates to the CLI's body;
 2. problems pass through: 400 and 404 (no key: BYPASS, never stored, each
    request reaches a replica), the domain 422 (keyed and cached like a
    result): status, application/problem+json and the CLI's body; an old
    path without /v1 (no key) passes its 308 through; POST /v1/scene
    keyed on its body: MISS then HIT;
 3. load-dependent answers are not cached: a replica with a 10 ms compute
    deadline answers a heavy request with the deadline 422, no-store, and
    the same request again reaches it (a MISS, never a HIT); a replica
    whose one compute worker and one queue slot are taken (two slow
    requests of ours) answers 503 (no-store, Retry-After; its key is
    still given: that needs no worker); once they are done the same
    request is a 200 MISS (the 503 was not stored) then a HIT.

usage: cache_key.py SOURCE_DIR BUCKLED CLI [--nginx PATH]
"""
import argparse
import gzip
import http.client
import json
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fault  # noqa: E402  (Replica, nginx_conf, free_port)

ERR = []
PASS = [0]


def check(cond, msg):
    if cond:
        PASS[0] += 1
    else:
        ERR.append(msg)
        print("cache_key: FAIL: " + msg, file=sys.stderr)
    return cond


# spellings of one request each; the first is the one the CLI is asked
GROUPS = [
    ["/v1/alpha?beta=2", "/v1/alpha?beta=2.0", "/v1/alpha?beta=2e0&tol=1e-10",
     "/v1/alpha?tol=1.0e-10&beta=2", "/v1/alpha?beta=%32", "/v1/alpha?&beta=2.000"],
    ["/v1/profile?type=II&beta=2&xi=0.5,1,2", "/v1/profile?xi=.5,1,2&beta=2.00&type=II",
     "/v1/profile?format=json&type=II&xi=0.50,1.0,2&beta=2"],
    ["/v1/tension?spectrum=thermal&lp=1&L=10&tau=1&n=5",
     "/v1/tension?n=5&tau=1.0&L=1e1&lp=1&spectrum=thermal"],
    ["/v1/alpha?beta=3.5", "/v1/alpha?beta=3.50", "/v1/alpha?tol=1e-10&beta=35e-1"],  # domain 422
]
NOKEY = [("/v1/alpha?beta=x", 400), ("/v1/alpha?beta=2&beta=3", 400), ("/v1/alpha?bogus=1&beta=2", 400),
         ("/v1/nope?x=1", 404)]
LEGACY = "/alpha?beta=2"  # a path of before v1: 308 to /v1/alpha?beta=2
HEAVY = "/v1/bulk?spectrum=flat&n_max=7e298&tau_min=1e-12&tau_max=1e3&n=100000"
SLOW = "/v1/bulk?spectrum=flat&n_max=%de298&tau_min=1e-12&tau_max=1e3&n=30000"  # ~1 s each


def cli(cli_path, target, tmp, body=None):
    """(status, body) of the CLI for target (its problem's status field)."""
    if body is not None:
        f = os.path.join(tmp, "scene.json")
        with open(f, "wb") as fh:
            fh.write(body)
        argv = [cli_path, "scene", f]
    else:
        path, _, q = target.partition("?")
        argv = [cli_path, path[len("/v1/"):]] + [kv for kv in q.split("&") if kv]
    p = subprocess.run(argv, capture_output=True, timeout=60)
    if p.returncode == 0:
        return 200, p.stdout
    return json.loads(p.stdout)["status"], p.stdout


def get(port, target, method="GET", body=None, extra=None):
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
    hdr = {"Content-Type": "application/json"} if body is not None else {}
    hdr.update(extra or {})
    c.request(method, target, body=body, headers=hdr)
    r = c.getresponse()
    data = r.read()
    h = {k.lower(): v for k, v in r.getheaders()}
    c.close()
    return r.status, data, h


def log_lines(replicas, needle):
    n = 0
    for r in replicas:
        r.log.flush()
        with open(r.log.name) as fh:
            n += sum(1 for line in fh if ('"GET %s"' % needle) in line or ('"GET %s?' % needle) in line)
    return n


def requests_logged(replicas, prefix):
    """Access-log lines whose target starts with prefix, over all logs of
    the replicas (every start of each)."""
    n = 0
    for r in replicas:
        for f in os.listdir(r.tmp):
            if f.startswith(r.name + "-") and f.endswith(".log"):
                with open(os.path.join(r.tmp, f)) as fh:
                    n += sum(1 for line in fh if (' "GET ' + prefix) in line)
    return n


def settled(count, want, timeout=5.0):
    """count() once it reached want (polled, at most timeout s) and 0.2 s
    more passed: a replica writes its access-log line when the answer is
    sent, which may be just after the client read it."""
    end = time.time() + timeout
    while count() < want and time.time() < end:
        time.sleep(0.02)
    time.sleep(0.2)
    return count()


def metric(port, name):
    """A gauge of a replica's /metrics (-1 if absent)."""
    s, body, _ = get(port, "/metrics")
    for line in body.decode().splitlines():
        if line.startswith(name + " "):
            return int(float(line.split()[1]))
    return -1


def wait_metric(port, name, want, timeout=10.0):
    end = time.time() + timeout
    while metric(port, name) < want and time.time() < end:
        time.sleep(0.01)
    return metric(port, name) >= want


class Tier:
    """nginx with buckle.conf in front of the given replica ports."""

    def __init__(self, nginx, src, tmp, ports, rewrite=()):
        self.tmp = tmp
        os.makedirs(tmp, exist_ok=True)
        os.chmod(tmp, 0o755)
        self.port = fault.free_port()
        conf = fault.nginx_conf(src, tmp, self.port, ports)
        with open(conf) as fh:
            text = fh.read()
        for a, b in rewrite:
            if a not in text:
                raise SystemExit("cache_key: %r not in buckle.conf" % a)
            text = text.replace(a, b)
        with open(conf, "w") as fh:
            fh.write(text)
        self.p = subprocess.Popen([nginx, "-p", tmp, "-e", os.path.join(tmp, "error.log"), "-c", conf,
                                   "-g", "daemon off;"], stderr=subprocess.PIPE, text=True)
        for _ in range(100):
            try:
                socket.create_connection(("127.0.0.1", self.port), 0.2).close()
                return
            except OSError:
                if self.p.poll() is not None:
                    raise SystemExit("cache_key: nginx did not start: " + self.p.stderr.read())
                time.sleep(0.05)
        raise SystemExit("cache_key: nginx does not listen")

    def stored(self):
        """Entries nginx has committed to its result cache: files named by
        their key's MD5 (temp files, beside them, carry a suffix)."""
        n = 0
        for _, _, files in os.walk(os.path.join(self.tmp, "cache")):
            n += sum(1 for f in files if re.fullmatch(r"[0-9a-f]{32}", f))
        return n

    def committed(self, before):
        """The answer after `before` stored entries is in the cache (polled,
        at most 5 s): nginx commits an entry just after its last byte left,
        so a repeat sent at once can arrive first."""
        return settled(self.stored, before + 1) == before + 1

    def stop(self):
        if self.p.poll() is None:
            self.p.terminate()  # the master stops its workers
            try:
                self.p.wait(10)
            except subprocess.TimeoutExpired:
                self.p.kill()
                self.p.wait()


def spellings(tier, reps, cli_path, tmp):
    """Part 1: one entry per group of spellings."""
    stats = {"groups": len(GROUPS), "spellings": sum(len(g) for g in GROUPS)}
    hits = misses = 0
    for g in GROUPS:
        st, want = cli(cli_path, g[0], tmp)
        path = g[0].split("?")[0]
        before = log_lines(reps, path)
        keys_before = requests_logged(reps, "/cache-key" + path)
        seen = []
        for rnd in range(2):
            if rnd == 1:
                keys_round1 = settled(lambda: requests_logged(reps, "/cache-key" + path),
                                      keys_before + len(g))
            for t in g:
                s, body, h = get(tier.port, t)
                seen.append(h.get("x-cache-status"))
                check(s == st, "%s: status %d, CLI %d" % (t, s, st))
                check(body == want, "%s: body differs from the CLI's for %s" % (t, g[0]))
                ct = h.get("content-type", "")
                check(ct.startswith("application/problem+json") if st != 200 else "problem" not in ct,
                      "%s: Content-Type %s for status %d" % (t, ct, st))
                if st == 200:
                    seen_etag = h.get("etag")
                    check(seen_etag and seen_etag == get(tier.port, g[0])[2].get("etag"),
                          "%s: ETag %s differs from %s's" % (t, seen_etag, g[0]))
        hits += seen.count("HIT")
        misses += seen.count("MISS")
        check(seen[0] == "MISS" and all(x == "HIT" for x in seen[1:]),
              "%s: cache statuses %s, want one MISS then HITs" % (path, seen))
        asked_rep = settled(lambda: log_lines(reps, path), before + 1) - before
        check(asked_rep == 1, "%s: the replicas were asked %d times for %d spellings, want 1"
              % (path, asked_rep, len(g)))
        asked = keys_round1 - keys_before
        check(asked == len(g), "%s: %d key requests in round 1 for %d spellings" % (path, asked, len(g)))
        again = requests_logged(reps, "/cache-key" + path) - keys_round1
        check(again == 0, "%s: %d key requests in round 2 (want 0: keys cached)" % (path, again))
    stats.update(hits=hits, misses=misses)
    return stats


def gzip_variant(tier, cli_path, tmp):
    """Part 1b: the daemon gzips large bodies for Accept-Encoding: gzip
    (Vary: Accept-Encoding): nginx keeps that variant under the same key,
    one MISS then HITs over the spellings, and the identity one stays."""
    g = GROUPS[2]
    st, want = cli(cli_path, g[0], tmp)
    seen = []
    for t in g + g:
        s, body, h = get(tier.port, t, extra={"Accept-Encoding": "gzip"})
        seen.append(h.get("x-cache-status"))
        check(s == 200 and h.get("content-encoding") == "gzip" and "accept-encoding" in h.get("vary", "").lower(),
              "%s gzip: %d, Content-Encoding %s, Vary %s" % (t, s, h.get("content-encoding"), h.get("vary")))
        check(gzip.decompress(body) == want, "%s gzip: the inflated body is not the CLI's" % t)
    check(seen[0] == "MISS" and all(x == "HIT" for x in seen[1:]), "gzip variant: cache statuses %s" % seen)
    s, body, h = get(tier.port, g[-1])
    check(body == want and h.get("content-encoding") is None and h.get("x-cache-status") == "HIT",
          "identity after gzip: %s, Content-Encoding %s" % (h.get("x-cache-status"), h.get("content-encoding")))


def problems(tier, reps, cli_path, tmp, src):
    """Part 2: problems without a key pass through uncached; POST /scene."""
    for t, st_want in NOKEY:
        st, want = cli(cli_path, t, tmp)
        check(st == st_want, "%s: the CLI says %d, want %d" % (t, st, st_want))
        path = t.split("?")[0]
        before = log_lines(reps, path)
        for _ in range(2):
            s, body, h = get(tier.port, t)
            # (a 404's detail names the daemon's path, /v1/nope, the CLI's /nope)
            check(s == st and (body == want or st == 404), "%s: %d %r, CLI %d %r"
                  % (t, s, body[:80], st, want[:80]))
            check(h.get("content-type", "").startswith("application/problem+json"),
                  "%s: Content-Type %s" % (t, h.get("content-type")))
            check(h.get("x-cache-status") == "BYPASS", "%s: X-Cache-Status %s, want BYPASS"
                  % (t, h.get("x-cache-status")))
        check(settled(lambda: log_lines(reps, path), before + 2) - before == 2,
              "%s: not both requests reached a replica" % t)
    for _ in range(2):
        s, body, h = get(tier.port, LEGACY)
        check(s == 308 and h.get("location") == "/v1" + LEGACY and h.get("x-cache-status") == "BYPASS",
              "%s: %d, Location %s, X-Cache-Status %s (want 308 to /v1, BYPASS)"
              % (LEGACY, s, h.get("location"), h.get("x-cache-status")))
    with open(os.path.join(src, "docs", "scene-actin.json"), "rb") as fh:
        scene = fh.read()
    st, want = cli(cli_path, None, tmp, scene)
    seen = []
    stored = tier.stored()
    for i in range(2):
        if i == 1:  # no key subrequest in between, as for GET: wait for it
            check(tier.committed(stored), "POST /scene: nginx did not store the answer")
        s, body, h = get(tier.port, "/v1/scene", "POST", scene)
        check(s == st and body == want, "POST /scene: %d, body %s the CLI's" % (s, "=" if body == want else "!="))
        seen.append(h.get("x-cache-status"))
    check(seen == ["MISS", "HIT"], "POST /scene: cache statuses %s" % seen)


def deadline(tier, rep, cli_path, tmp):
    """Part 3a: the deadline 422 (10 ms) is no-store; the same request again
    reaches the replica (never a HIT), whatever it answers then (the
    deadline is polled, so a warm second run may finish: a 200 MISS)."""
    before = log_lines([rep], "/v1/bulk")
    s, body, h = get(tier.port, HEAVY)
    ptype = json.loads(body).get("type", "") if s != 200 else ""
    check(s == 422 and ptype.endswith("deadline-exceeded"),
          "deadline: status %d, type %s (want the deadline 422)" % (s, ptype))
    check("no-store" in h.get("cache-control", ""), "deadline: Cache-Control %s, want no-store"
          % h.get("cache-control"))
    s, body, h = get(tier.port, HEAVY)
    check(h.get("x-cache-status") == "MISS", "deadline, again: X-Cache-Status %s (%d), want MISS"
          % (h.get("x-cache-status"), s))
    check(settled(lambda: log_lines([rep], "/v1/bulk"), before + 2) - before == 2,
          "the request after the deadline 422 did not reach the replica")


def overload(tier, rep, cli_path, tmp):
    """Part 3b: 503 while the one compute worker and the one queue slot are
    taken by two slow requests sent to the replica directly."""
    target = "/v1/alpha?beta=2.25"
    st, want = cli(cli_path, target, tmp)
    slow = [threading.Thread(target=get, args=(rep.port, SLOW % k)) for k in (1, 2)]
    slow[0].start()
    check(wait_metric(rep.port, "buckled_workers_busy", 1), "overload: the first slow request is not running")
    slow[1].start()
    check(wait_metric(rep.port, "buckled_queue_depth", 1), "overload: the second slow request is not queued")
    s, body, h = get(tier.port, target)
    check(s == 503, "overload: status %d, want 503" % s)
    check("no-store" in h.get("cache-control", "") and h.get("retry-after"),
          "overload: Cache-Control %s, Retry-After %s" % (h.get("cache-control"), h.get("retry-after")))
    check(h.get("content-type", "").startswith("application/problem+json"),
          "overload: Content-Type %s" % h.get("content-type"))
    check(h.get("x-cache-status") == "MISS", "overload: X-Cache-Status %s" % h.get("x-cache-status"))
    for th in slow:
        th.join(120)
    seen = []
    stored = tier.stored()
    for i in range(2):
        if i == 1:
            check(tier.committed(stored), "after overload: nginx did not store the answer")
        s, body, h = get(tier.port, target)
        check(s == st and body == want, "after overload %d: %d, body %s the CLI's"
              % (i, s, "=" if body == want else "!="))
        seen.append(h.get("x-cache-status"))
    check(seen == ["MISS", "HIT"], "after overload: cache statuses %s (a 503 was cached?)" % seen)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("src")
    ap.add_argument("buckled")
    ap.add_argument("cli")
    ap.add_argument("--nginx", default="/usr/sbin/nginx")
    a = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="buckle-cachekey.")
    os.chmod(tmp, 0o755)
    reps, tiers = [], []
    stats = {}
    try:
        A = fault.Replica("A", a.buckled, tmp)
        B = fault.Replica("B", a.buckled, tmp)
        reps += [A, B]
        t = Tier(a.nginx, a.src, os.path.join(tmp, "tier"), (A.port, B.port))
        tiers.append(t)
        stats.update(spellings(t, [A, B], a.cli, tmp))
        gzip_variant(t, a.cli, tmp)
        problems(t, [A, B], a.cli, tmp, a.src)
        # load-dependent answers: one replica as both upstream servers,
        # never marked failed (max_fails=0), so that its answer reaches us
        nofail = [("max_fails=1", "max_fails=0")]
        C = fault.Replica("C", a.buckled, tmp, extra=["--deadline", "0.01"])
        reps.append(C)
        t = Tier(a.nginx, a.src, os.path.join(tmp, "tier-c"), (C.port, C.port), nofail)
        tiers.append(t)
        deadline(t, C, a.cli, tmp)
        D = fault.Replica("D", a.buckled, tmp, extra=["--workers", "1", "--queue", "1",
                                                      "--queue-share", "1"])
        reps.append(D)
        t = Tier(a.nginx, a.src, os.path.join(tmp, "tier-d"), (D.port, D.port), nofail)
        tiers.append(t)
        overload(t, D, a.cli, tmp)
    finally:
        for t in tiers:
            t.stop()
        for r in reps:
            if r.p.poll() is None:
                r.p.send_signal(signal.SIGTERM)
                try:
                    r.p.wait(30)
                except subprocess.TimeoutExpired:
                    r.p.kill()
                    r.p.wait()
        if ERR:
            print("cache_key: kept %s for inspection" % tmp, file=sys.stderr)
        else:
            shutil.rmtree(tmp, ignore_errors=True)
    print("cache_key: " + json.dumps(stats))
    print("cache_key: %d passed, %d failed" % (PASS[0], len(ERR)))
    sys.exit(1 if ERR else 0)


if __name__ == "__main__":
    main()
