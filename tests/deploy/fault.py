#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The fault test of the cache tier (issue 15), loopback only, bounded.

nginx (Debian's package) runs deploy/nginx/buckle.conf, its ports and paths
rewritten, in front of two buckled replicas A and B (127.0.0.1, port 0).
CLIENTS threads send a stream of REQUESTS mixed requests through nginx:
repeated ones (served by nginx's cache after the first) and unique ones
(computed by a replica), GET and POST /scene, 200, 422 and 400 answers.
At 25 % of the stream A is killed with SIGKILL, at 45 % it is restarted on
its port, at 65 % B gets SIGTERM while requests are in flight.

Asserted: no failed request (every status is the CLI's, every body byte for
byte the CLI's `buckle ENDPOINT k=v ...` output); nginx retried on the other
replica (its error log names failed upstream attempts); X-Cache-Status: every
repeated cacheable request after its first is a HIT, each cacheable target
misses once at most, 400s are never cached; B exits 0 after finishing the
requests it had when SIGTERM came (its access log shows requests that began
before and ended after the signal, none aborted, each with the status
expected).

usage: fault.py SOURCE_DIR BUCKLED CLI [--requests N] [--clients N] [--json FILE]
"""
import argparse
import calendar
import concurrent.futures as cf
import http.client
import json
import os
import random
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

ERR = []


def fail(msg):
    ERR.append(msg)
    print("fault: FAIL: " + msg, file=sys.stderr)


# --- the request mix ---------------------------------------------------------

def targets(src):
    """(name, method, path, body, cli argv tail, repeated?) for the stream."""
    rep = [
        ("alpha", "alpha?beta=2"), ("alpha", "alpha?beta=1.5"),
        ("profile", "profile?type=II&beta=2&xi=0.5,1,2"),
        ("profile", "profile?type=I&beta=0&alpha_inf=1&xi_max=5&n=11&format=csv"),
        ("bulk", "bulk?spectrum=flat&n_max=1e20&tau_min=1e-12&tau_max=1e3&n=50"),
        ("tension", "tension?spectrum=thermal&lp=1&L=10&tau=1&n=5"),
        ("exponents", "exponents?beta=0.5"),
        ("amplification", "amplification?alpha=2&n=5"),
        ("alpha/curve", "alpha/curve?beta_min=1.1&beta_max=2.9&n=5"),
        ("alpha", "alpha?beta=3.5"),          # 422, cached 60 s
        ("alpha", "alpha?beta=x"),            # 400, no-store
    ]
    out = [(n, "GET", "/v1/" + t, None, False) for n, t in rep]
    for f in ("scene-actin.json", "scene-microtubule.json"):
        with open(os.path.join(src, "docs", f), "rb") as fh:
            out.append(("scene", "POST", "/v1/scene", fh.read(), False))
    uniq = []
    for k in range(120):
        uniq.append(("alpha", "alpha?beta=%.6f" % (1.01 + 0.0163 * k)))
        uniq.append(("profile", "profile?type=II&beta=%.5f&xi_max=8&n=200" % (1.05 + 0.015 * k)))
        uniq.append(("bulk", "bulk?spectrum=flat&n_max=%de12&tau_min=1e-12&tau_max=1e3&n=1000" % (k + 1)))
        uniq.append(("tension", "tension?spectrum=thermal&lp=1&L=%d&tau=0.1&n=51" % (5 + k)))
    out += [(n, "GET", "/v1/" + t, None, True) for n, t in uniq]
    return out  # last field: unique (True) or repeated (False)


def heavy_targets():
    """Unique requests of ~0.2 s each (confined rod, N ~ 1e298): sent at
    SIGTERM time, so that the replica has work in flight when it comes."""
    return [("bulk", "GET", "/v1/bulk?spectrum=flat&n_max=%de298&tau_min=1e-12&tau_max=1e3&n=1000" % (k + 1),
             None, True) for k in range(HEAVY)]


HEAVY = 12


def cli_argv(cli, tmp, t, i):
    name, method, path, body, _ = t
    if method == "POST":
        f = os.path.join(tmp, "scene%d.json" % i)
        with open(f, "wb") as fh:
            fh.write(body)
        return [cli, "scene", f]
    q = path.split("?", 1)[1] if "?" in path else ""
    return [cli, path[1:].split("?")[0]] + [kv for kv in q.split("&") if kv]


def expected(cli, tmp, ts):
    """The CLI's body and status for every target (exit 0/2/3 -> 200/400/422)."""
    code = {0: 200, 2: 400, 3: 422}

    def run(i):
        p = subprocess.run(cli_argv(cli, tmp, ts[i], i), capture_output=True, timeout=60)
        if p.returncode not in code:
            raise SystemExit("fault: CLI exit %d for %s" % (p.returncode, ts[i][2]))
        return code[p.returncode], p.stdout

    with cf.ThreadPoolExecutor(2) as ex:
        return list(ex.map(run, range(len(ts))))


# --- processes ---------------------------------------------------------------

FAIL_TIMEOUT = 2.0  # fail_timeout of the upstream servers in deploy/nginx/buckle.conf


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Replica:
    def __init__(self, name, buckled, tmp, port=0, extra=()):
        self.name, self.buckled, self.tmp, self.extra = name, buckled, tmp, list(extra)
        self.start(port)

    def start(self, port):
        self.log = open(os.path.join(self.tmp, "%s-%d.log" % (self.name, time.time_ns())), "w+")
        self.p = subprocess.Popen([self.buckled, "--bind", "127.0.0.1", "--port", str(port),
                                   "--threads", "2", "--shutdown-timeout", "20",
                                   # a loaded test machine must not turn answers into
                                   # deadline 422s: this test is about failover
                                   "--deadline", "60"] + self.extra,
                                  stdout=subprocess.PIPE, stderr=self.log, text=True)
        line = self.p.stdout.readline()
        m = re.search(r"listening on .*:(\d+)$", line.strip())
        if not m:
            raise SystemExit("fault: replica %s did not start: %r" % (self.name, line))
        self.port = int(m.group(1))

    def busy(self):
        """buckled_workers_busy of its /metrics (0 if it cannot be read)."""
        try:
            c = http.client.HTTPConnection("127.0.0.1", self.port, timeout=2)
            c.request("GET", "/metrics")
            for line in c.getresponse().read().decode().splitlines():
                if line.startswith("buckled_workers_busy "):
                    return int(float(line.split()[1]))
        except (OSError, http.client.HTTPException, ValueError):
            pass
        return 0

    def healthy(self):
        try:
            c = http.client.HTTPConnection("127.0.0.1", self.port, timeout=2)
            c.request("GET", "/healthz")
            return c.getresponse().status == 200
        except OSError:
            return False


def nginx_conf(src, tmp, port, ports, workers=2):
    """deploy/nginx/buckle.conf with the replicas' ports, a listen port and
    paths under tmp, inside a top-level nginx.conf (also used by
    bench/cache_tier.sh).  Returns the file's path."""
    with open(os.path.join(src, "deploy", "nginx", "buckle.conf")) as fh:
        conf = fh.read()
    if len(re.findall(r"fail_timeout=%gs" % FAIL_TIMEOUT, conf)) != 2:
        raise SystemExit("fault: deploy/nginx/buckle.conf: fail_timeout is not %g s" % FAIL_TIMEOUT)
    subs = [(r"server 127\.0\.0\.1:8081 ", "server 127.0.0.1:%d " % ports[0]),
            (r"server 127\.0\.0\.1:8082 ", "server 127.0.0.1:%d " % ports[1]),
            (r"listen 127\.0\.0\.1:8080;", "listen 127.0.0.1:%d;" % port),
            (r"/var/cache/nginx/buckle ", os.path.join(tmp, "cache") + " "),
            (r"/var/cache/nginx/buckle-keys ", os.path.join(tmp, "cache-keys") + " ")]
    for pat, rep in subs:
        conf, n = re.subn(pat, rep, conf)
        if n != 1:
            raise SystemExit("fault: deploy/nginx/buckle.conf: %r found %d times" % (pat, n))
    user = "user root root;\n" if os.getuid() == 0 else ""
    top = (user + "worker_processes %d;\npid %s/nginx.pid;\nerror_log %s/error.log notice;\n"
           "events { worker_connections 512; }\nhttp {\n"
           "  access_log %s/access.log;\n  client_body_temp_path %s/body;\n"
           "  proxy_temp_path %s/proxy;\n  fastcgi_temp_path %s/fcgi;\n"
           "  uwsgi_temp_path %s/uwsgi;\n  scgi_temp_path %s/scgi;\n%s\n}\n"
           % ((workers,) + (tmp,) * 8 + (conf,)))
    path = os.path.join(tmp, "nginx.conf")
    with open(path, "w") as fh:
        fh.write(top)
    return path


# --- the stream --------------------------------------------------------------

class Stream:
    def __init__(self, port, ts, order, rate):
        self.port, self.ts, self.order, self.rate = port, ts, order, rate
        self.t0 = time.time()
        self.paced = True  # request i leaves at t0 + i / rate; False: at once
        self.lock = threading.Lock()
        self.next = 0
        self.done = 0
        self.inflight = 0
        self.results = [None] * len(order)
        self.extra = []  # (target index, result) of requests sent outside the order

    def fire(self, k):
        """Send target k now, in a thread of its own; its result is checked too."""
        def run():
            res = self.one_target(self.ts[k])
            with self.lock:
                self.extra.append((k, res))
        th = threading.Thread(target=run)
        th.start()
        return th

    def one(self, i):
        return self.one_target(self.ts[self.order[i]])

    def one_target(self, t):
        t0 = time.time()
        try:
            c = http.client.HTTPConnection("127.0.0.1", self.port, timeout=60)
            hdr = {"Content-Type": "application/json"} if t[3] is not None else {}
            c.request(t[1], t[2], body=t[3], headers=hdr)
            r = c.getresponse()
            body = r.read()
            res = (r.status, body, r.getheader("X-Cache-Status"), t0, time.time(), None)
            c.close()
        except (OSError, http.client.HTTPException) as e:
            res = (None, b"", None, t0, time.time(), repr(e))
        return res

    def worker(self):
        while True:
            with self.lock:
                i = self.next
                if i >= len(self.order):
                    return
                self.next += 1
            if self.paced:
                time.sleep(max(0.0, self.t0 + i / self.rate - time.time()))
            with self.lock:
                self.inflight += 1
            res = self.one(i)
            with self.lock:
                self.results[i] = res
                self.inflight -= 1
                self.done += 1


def run_stream(stream, clients, events):
    stream.t0 = time.time()
    th = [threading.Thread(target=stream.worker) for _ in range(clients)]
    for t in th:
        t.start()
    n = len(stream.order)
    for frac, what in events:
        deadline = time.time() + 120
        while stream.done < frac * n and time.time() < deadline:
            time.sleep(0.002)
        what()
    for t in th:
        t.join(300)
    if any(t.is_alive() for t in th):
        raise SystemExit("fault: clients still running after 300 s")


# --- checks ------------------------------------------------------------------

LOG = re.compile(r'^(\S+)Z \S+ "(\S+) (\S+)" (\d+) \d+ ([0-9.]+)ms \S+( aborted)?$')


def parse_log(path):
    out = []
    with open(path) as fh:
        for line in fh:
            m = LOG.match(line.strip())
            if m:
                end = calendar.timegm(time.strptime(m.group(1)[:19], "%Y-%m-%dT%H:%M:%S")) \
                    + float("0" + m.group(1)[19:])
                out.append((end - float(m.group(5)) / 1e3, end, m.group(3), int(m.group(4)),
                            bool(m.group(6))))
    return out


def check_results(stream, ts, want):
    failed = mismatched = 0
    rows = list(zip(stream.order, stream.results)) + stream.extra
    for i, (k, r) in enumerate(rows):
        t = ts[k]
        st, body = want[k]
        if r is None or r[5] is not None:
            failed += 1
            fail("request %d %s %s: %s" % (i, t[1], t[2], r and r[5]))
        elif r[0] != st:
            failed += 1
            fail("request %d %s: status %s, CLI says %d: %r" % (i, t[2], r[0], st, r[1][:200]))
        elif r[1] != body:
            mismatched += 1
            at = next((k for k in range(min(len(body), len(r[1]))) if body[k] != r[1][k]),
                      min(len(body), len(r[1])))
            fail("request %d %s: body differs from the CLI's (%d vs %d bytes, from byte %d: %r vs %r; X-Cache-Status %s)"
                 % (i, t[2], len(r[1]), len(body), at, r[1][at:at + 60], body[at:at + 60], r[2]))
    return failed, mismatched


def check_cache(stream, ts, want):
    """Per target: statuses seen.  Returns (hits, misses, others)."""
    seen = {}
    for i, r in enumerate(stream.results):
        if r and r[5] is None:
            seen.setdefault(stream.order[i], []).append(r[2])
    hits = sum(s.count("HIT") for s in seen.values())
    for k, s in seen.items():
        st = want[k][0]
        if st == 400:
            if "HIT" in s:
                fail("%s: a 400 was served from the cache" % ts[k][2])
            continue
        if s.count("MISS") > 1:
            fail("%s: %d misses (%s): the cache or its lock did not hold" % (ts[k][2], s.count("MISS"), s))
        if len(s) - s.count("HIT") > 1:
            fail("%s: cache statuses %s: more than the first was not a HIT" % (ts[k][2], s))
    rep = sum(len(s) for k, s in seen.items() if want[k][0] != 400 and not ts[k][4])
    distinct = sum(1 for k in seen if want[k][0] != 400 and not ts[k][4])
    return hits, rep, distinct


def check_drain(log, t_term, want_by_path):
    """B's access log: every request it had begun when SIGTERM came ended
    with its expected status, none aborted.  Requests that reached B after
    the signal on a kept-alive connection may be cut when it stops (nginx
    retries them elsewhere): counted, not failed.  Log times are cut to
    the millisecond below: a request surely began before the signal if its
    logged end - duration + 1 ms is before it."""
    rows = parse_log(log)
    if not rows:
        fail("replica B logged nothing")
        return 0, 0, 0
    had = [r for r in rows if r[0] + 0.001 < t_term]
    flight = [r for r in had if r[1] > t_term]
    for r in had:
        if r[4]:
            fail("replica B aborted %s, begun before SIGTERM" % r[2])
        if r[2] in want_by_path and want_by_path[r[2]] != r[3]:
            fail("replica B answered %s with %d" % (r[2], r[3]))
    if not flight:
        fail("no request was in flight at replica B when SIGTERM came (%d logged)" % len(rows))
    late_cut = sum(1 for r in rows if r[0] + 0.001 >= t_term and r[4])
    return len(flight), len(rows), late_cut


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("src")
    ap.add_argument("buckled")
    ap.add_argument("cli")
    ap.add_argument("--requests", type=int, default=1200)
    ap.add_argument("--clients", type=int, default=8)
    ap.add_argument("--rate", type=float, default=200.0, help="requests per second, paced part")
    ap.add_argument("--nginx", default="/usr/sbin/nginx")
    ap.add_argument("--json")
    a = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="buckle-fault.")
    os.chmod(tmp, 0o755)
    procs = []
    try:
        ts = targets(a.src)
        heavy = list(range(len(ts), len(ts) + HEAVY))
        ts += heavy_targets()
        want = expected(a.cli, tmp, ts)
        rnd = random.Random(15)
        uniq = [k for k, t in enumerate(ts) if t[4] and k not in heavy]
        rep = [k for k, t in enumerate(ts) if not t[4]]
        n_uniq = min(len(uniq), a.requests // 3)
        order = rnd.sample(uniq, n_uniq) + [rnd.choice(rep) for _ in range(a.requests - n_uniq)]
        rnd.shuffle(order)

        A = Replica("A", a.buckled, tmp)
        B = Replica("B", a.buckled, tmp)
        procs += [A, B]
        port = free_port()
        conf = nginx_conf(a.src, tmp, port, (A.port, B.port))
        ng = subprocess.Popen([a.nginx, "-p", tmp, "-e", os.path.join(tmp, "error.log"),
                               "-c", conf, "-g", "daemon off;"], stderr=subprocess.PIPE, text=True)
        for _ in range(100):
            try:
                socket.create_connection(("127.0.0.1", port), 0.2).close()
                break
            except OSError:
                if ng.poll() is not None:
                    raise SystemExit("fault: nginx did not start: " + ng.stderr.read())
                time.sleep(0.05)
        stream = Stream(port, ts, order, a.rate)
        marks = {}

        def kill_a():
            marks["kill"] = time.time()
            A.p.send_signal(signal.SIGKILL)
            A.p.wait()

        def restart_a():
            marks["restart"] = time.time()
            old = A.port
            for _ in range(50):
                try:
                    A.start(old)
                    break
                except SystemExit:
                    time.sleep(0.1)
            if A.port != old or not A.healthy():
                raise SystemExit("fault: replica A did not come back on port %d" % old)
            # back in nginx's rotation: the failure marks nginx set while A
            # was down expire fail_timeout after the last one, and A got traffic
            time.sleep(FAIL_TIMEOUT)
            for _ in range(1000):
                A.log.flush()
                if os.path.getsize(A.log.name) > 0:
                    break
                time.sleep(0.01)
            marks["rejoined"] = time.time() - marks["restart"]

        def term_b():
            # slow requests go out (nginx balances them over A and B: ~6 x
            # 0.2 s of work each, on 2 threads); once B computes one of them
            # (its /metrics; at most 5 s on a loaded machine) it is in the
            # middle of them (its access log shows it, check_drain)
            for k in heavy:
                marks.setdefault("heavy", []).append(stream.fire(k))
            end = time.time() + 5
            while B.busy() < 1 and time.time() < end:
                time.sleep(0.005)
            marks["inflight_at_term"] = stream.inflight
            marks["term"] = time.time()
            B.p.send_signal(signal.SIGTERM)

        t0 = time.time()
        run_stream(stream, a.clients, [(0.2, kill_a), (0.35, restart_a), (0.8, term_b)])
        for th in marks["heavy"]:
            th.join(120)
        wall = time.time() - t0
        b_rc = B.p.wait(30)
        if b_rc != 0:
            fail("replica B exited %s after SIGTERM" % b_rc)

        failed, mismatched = check_results(stream, ts, want)
        hits, rep_n, distinct = check_cache(stream, ts, want)
        if hits < rep_n - distinct:
            fail("%d HITs for %d repeated cacheable requests of %d targets: want >= %d"
                 % (hits, rep_n, distinct, rep_n - distinct))
        want_by_path = {t[2]: want[k][0] for k, t in enumerate(ts) if t[1] == "GET"}
        B.log.flush()
        in_flight, b_rows, late_cut = check_drain(B.log.name, marks["term"], want_by_path)
        with open(os.path.join(tmp, "error.log")) as fh:
            elog = fh.read()
        upstream_errors = len(re.findall(r"upstream|connect\(\) failed", elog))
        if upstream_errors == 0:
            fail("nginx logged no failed upstream attempt: the faults did not reach it")
        stats = {"requests": len(order) + len(stream.extra), "clients": a.clients, "seconds": round(wall, 2),
                 "failed": failed, "body_mismatches": mismatched, "cache_hits": hits,
                 "repeated_cacheable": rep_n, "distinct_repeated_cacheable": distinct,
                 "unique_requests": n_uniq, "nginx_upstream_errors_logged": upstream_errors,
                 "b_in_flight_at_sigterm": in_flight, "b_requests_logged": b_rows,
                 "b_cut_after_sigterm_retried": late_cut,
                 "a_rejoined_after_s": round(marks["rejoined"], 2),
                 "client_inflight_at_sigterm": marks["inflight_at_term"],
                 "b_exit": b_rc}
        print("fault: " + json.dumps(stats))
        if a.json:
            with open(a.json, "w") as fh:
                json.dump(stats, fh, indent=1)
        ng.send_signal(signal.SIGQUIT)
        ng.wait(30)
        A.p.send_signal(signal.SIGTERM)
        if A.p.wait(30) != 0:
            fail("replica A exited %s on SIGTERM" % A.p.returncode)
    finally:
        for r in procs:
            if r.p.poll() is None:
                r.p.kill()
                r.p.wait()
        if "ng" in dir() and ng.poll() is None:
            ng.terminate()  # the master stops its workers (SIGKILL would orphan them)
            try:
                ng.wait(10)
            except subprocess.TimeoutExpired:
                ng.kill()
                ng.wait()
        if ERR:
            print("fault: kept %s for inspection" % tmp, file=sys.stderr)
        else:
            shutil.rmtree(tmp, ignore_errors=True)
    if ERR:
        print("fault: %d check(s) failed" % len(ERR))
        sys.exit(1)
    print("fault: all checks passed")


if __name__ == "__main__":
    main()
