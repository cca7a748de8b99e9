#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""test_hostile.py -- buckled against hostile and mistaken clients (issue 11).

    test_hostile.py GROUP BUCKLED

GROUP
  matrix      >= 200 hostile or mistaken requests, raw on a socket: each
              asserts the exact status, problem type and param, an answer
              within the compute deadline + 1 s, and /healthz answering
              right after it.
  thresholds  10 ... 5000 query arguments and 1 ... 64 KiB targets: each a
              problem document (or the result) within 100 ms; the daemon
              must exit 0 on SIGTERM (under the LeakSanitizer build a leak
              makes that exit non-zero).
  dos         900 idle or trickling connections from 127.0.0.2 while a
              client on 127.0.0.1 gets 200s within 100 ms; slow clients cut
              by the header deadline; out of file descriptors, no spinning.
  share       one address (127.0.0.2) flooding the compute queue gets its
              own 503s while another (127.0.0.1) is served; the queue and
              worker gauges and the rejection counters of /metrics.
  encoding    gzip negotiation, Vary, cached gzip bytes, 304 headers, 412 on
              a conditional POST, 415 on an encoded body (issue 13).
  saturate    every worker busy with maximal-cost requests (and the queue
              full) while /healthz and cached answers keep p99 <= 50 ms;
              a client that disconnects cancels its computation; SIGTERM
              answers what is running within --shutdown-timeout.

Only loopback (127.0.0.1, 127.0.0.2); every wait is bounded; the daemon is
started here with --port 0 and killed on any exit.
"""
import json
import os
import re
import signal
import socket
import subprocess
import sys
import threading
import time

PASS = 0
FAIL = 0
# latency bounds are for a plain build; sanitizer stages (deploy/test.sh)
# scale them by BK_LATENCY_SLACK
SLACK = float(os.environ.get("BK_LATENCY_SLACK", "1"))


def ok(cond, what):
    global PASS, FAIL
    if cond:
        PASS += 1
    else:
        FAIL += 1
        print("FAIL:", what, flush=True)


def done(name):
    print(f"{name}: {PASS} passed, {FAIL} failed")
    sys.exit(1 if FAIL else 0)


class Daemon:
    def __init__(self, exe, *args):
        self.p = subprocess.Popen([exe, "--port", "0", "--no-access-log", *args],
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        line = self.p.stdout.readline()
        m = re.search(r":(\d+)$", line.strip())
        if not m:
            self.p.kill()
            raise SystemExit("buckled did not start: " + line + self.p.stderr.read())
        self.port = int(m.group(1))

    def stop(self, timeout=30):
        self.p.send_signal(signal.SIGTERM)
        try:
            rc = self.p.wait(timeout)
        except subprocess.TimeoutExpired:
            self.p.kill()
            rc = -999
        err = self.p.stderr.read()
        if rc != 0:
            print(err[-3000:])
        return rc

    def kill(self):
        if self.p.poll() is None:
            self.p.kill()
            self.p.wait()


def parse(data):
    """(status, headers dict lower-case, body bytes) of the first response."""
    head, _, body = data.partition(b"\r\n\r\n")
    lines = head.split(b"\r\n")
    m = re.match(rb"HTTP/1\.[01] (\d{3})", lines[0] if lines else b"")
    status = int(m.group(1)) if m else 0
    if status == 100:  # Expect: 100-continue
        return parse(body)
    hdr = {}
    for ln in lines[1:]:
        k, _, v = ln.partition(b":")
        hdr.setdefault(k.strip().lower().decode("latin-1"), v.strip().decode("latin-1"))
    n = int(hdr.get("content-length", len(body)))
    return status, hdr, body[:n]


def raw(port, data, timeout=10.0, src="127.0.0.1"):
    """Send data, read one response; (status, headers, body, seconds).
    Once the head is in, the body's chunks are only counted and joined at
    the end: parsing the whole buffer after every chunk made reading a
    15 MB body quadratic, up to a second of the client's own CPU (seconds
    under load) inside the daemon's measured answer time."""
    t0 = time.monotonic()
    s = socket.socket()
    s.settimeout(timeout)
    s.bind((src, 0))
    s.connect(("127.0.0.1", port))
    out, rest, missing = b"", [], None
    try:
        s.sendall(data)
        while True:
            d = s.recv(1 << 20)
            if not d:
                break
            if missing is not None:  # the head is parsed: count the body
                rest.append(d)
                missing -= len(d)
                if missing <= 0:
                    break
                continue
            out += d
            if b"\r\n\r\n" in out:
                st, h, b = parse(out)
                if st != 100 and "content-length" in h:
                    missing = int(h["content-length"]) - len(b)
                    if missing <= 0:
                        break
    except (socket.timeout, ConnectionResetError, BrokenPipeError):
        pass
    s.close()
    st, h, b = parse(out + b"".join(rest))
    return st, h, b, time.monotonic() - t0


API_EPS = {"alpha", "alpha/curve", "exponents", "profile", "amplification", "bulk", "modes",
           "tension", "scene", "simulate"}


def v1(target):
    """The API lives under /v1: "/alpha?beta=2" is sent as "/v1/alpha?beta=2"."""
    path = target.split("?")[0]
    return "/v1" + target if path[1:] in API_EPS else target


def get(port, target, extra=b"", src="127.0.0.1", timeout=10.0):
    req = b"GET " + v1(target).encode() + b" HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n"
    return raw(port, req + extra + b"\r\n", timeout, src)


def request(method, target, headers=(), body=None, host=True):
    target = v1(target)
    h = b"".join(x.encode() + b"\r\n" for x in headers)
    if host:
        h = b"Host: 127.0.0.1\r\n" + h
    if body is not None and not any(x.lower().startswith(("content-length", "transfer-encoding"))
                                    for x in headers):
        h += b"Content-Length: %d\r\n" % len(body)
    return (method.encode() + b" " + target.encode() + b" HTTP/1.1\r\n" + h +
            b"Connection: close\r\n\r\n" + (body or b""))


# ---- the matrix ----------------------------------------------------------------
GET_EPS = ["alpha", "alpha/curve", "exponents", "profile", "amplification", "bulk", "modes",
           "tension", "healthz", "metrics", "openapi.yaml", ""]
P = "invalid-parameter"
SCENE_OK = {"rod": {"L": 10e-6, "lp": 17e-6}, "solvent": {"eta": 1e-3, "T": 293.15},
            "initial": {"spectrum": "thermal"}, "times": [1e-4, 1e-2],
            "observables": ["tension_mid", "lambda"], "tol": 1e-6}
JSON = "Content-Type: application/json"


def scene(**kw):
    b = json.loads(json.dumps(SCENE_OK))
    for k, v in kw.items():
        if "." in k:
            a, c = k.split(".")
            b[a][c] = v
        else:
            b[k] = v
    return json.dumps(b).encode()


SIM_OK = {"rod": {"L": 1, "M": 32, "ends": "hinged"},
          "initial": {"modes": "flat", "n_max": 4, "eps0": 1e-6},
          "times": [1e-4, 1e-2], "observables": ["tension_mean", "Phi_mid"], "tol": 1e-5}


def sim(**kw):
    """SIM_OK with members replaced ("rod.M": 7) or removed (value ...)."""
    b = json.loads(json.dumps(SIM_OK))
    for k, v in kw.items():
        a, _, c = k.partition(".")
        o, key = (b[a], c) if c else (b, a)
        if v is Ellipsis:
            o.pop(key, None)
        else:
            o[key] = v
    return json.dumps(b).encode()


def simulate_rows():
    """POST /simulate (issue 16): the reader's every member, the library's
    checks as the body names them, the cost refusal, the effects not
    simulated."""
    S = "/simulate"
    post = lambda body, hdr=(JSON,): request("POST", S, list(hdr), body)
    free = {"spectrum": "power", "beta": 2, "Lambda": 2000, "qmin": 0.02}
    return [
        ("simulate ok", post(sim()), 200, None, None),
        ("simulate free rod, contour, thermal", post(sim(**{"rod.ends": "free", "rod.L": 20, "rod.M": 40, "initial": {"spectrum": "thermal", "lp": 1000, "qmin": 0.2}, "times": [0.5], "realisations": 2})), 200, None, None),
        ("simulate text/plain", post(sim(), ["Content-Type: text/plain"]), 415, "unsupported-media-type", None),
        ("simulate no type", post(sim(), []), 415, "unsupported-media-type", None),
        ("simulate query", request("POST", S + "?seed=2", [JSON], sim()), 400, P, "seed"),
        ("simulate malformed", post(b'{"rod": '), 400, "malformed-body", None),
        ("simulate 10k deep", post(b"[" * 10000 + b"]" * 10000), 400, "malformed-body", None),
        ("simulate NaN", post(sim().replace(b"1e-05", b"NaN")), 400, "malformed-body", None),
        ("simulate 1e999", post(sim().replace(b"1e-05", b"1e999")), 400, "malformed-body", None),
        ("simulate duplicate member", post(sim()[:-1] + b', "tol": 1e-6}'), 400, "malformed-body", None),
        ("simulate 2 MiB announced", request("POST", S, [JSON, "Content-Length: 2097152"], b""), 413, "payload-too-large", None),
        ("simulate not an object", post(b"[1, 2]"), 400, P, None),
        ("simulate unknown member", post(sim(colour="red")), 400, P, "simulate"),
        ("simulate no rod", post(sim(rod=...)), 400, P, "simulate"),
        ("simulate rod unknown member", post(sim(**{"rod.d": 1})), 400, P, "rod"),
        ("simulate rod.L=0", post(sim(**{"rod.L": 0})), 400, P, "rod.L"),
        ("simulate rod.L=1e13", post(sim(**{"rod.L": 1e13})), 400, P, "rod.L"),
        ("simulate rod.L string", post(sim(**{"rod.L": "1"})), 400, P, "rod"),
        ("simulate rod.M=7", post(sim(**{"rod.M": 7})), 400, P, "rod.M"),
        ("simulate rod.M=2^20+1", post(sim(**{"rod.M": 1048577})), 400, P, "rod.M"),
        ("simulate rod.M=32.5", post(sim(**{"rod.M": 32.5})), 400, P, "rod.M"),
        ("simulate rod.M=1e300", post(sim(**{"rod.M": 1e300})), 400, P, "rod.M"),
        ("simulate rod.ends", post(sim(**{"rod.ends": "clamped"})), 400, P, "rod.ends"),
        ("simulate rod.zeta=0", post(sim(**{"rod.zeta": 0})), 400, P, "rod.zeta"),
        ("simulate rod.zeta=1.5", post(sim(**{"rod.zeta": 1.5})), 400, P, "rod.zeta"),
        ("simulate two initial kinds", post(sim(**{"initial.spectrum": "power"})), 400, P, "initial"),
        ("simulate no initial kind", post(sim(initial={"n_max": 4})), 400, P, "initial"),
        ("simulate initial.modes", post(sim(**{"initial.modes": "bumpy"})), 400, P, "initial.modes"),
        ("simulate initial.modes number", post(sim(**{"initial.modes": 1})), 400, P, "initial"),
        ("simulate initial.n_max=0", post(sim(**{"initial.n_max": 0})), 400, P, "initial.n_max"),
        ("simulate initial.n_max=M", post(sim(**{"initial.n_max": 32})), 422, "outside-domain", "initial.n_max"),
        ("simulate initial.N of before v1", post(sim(**{"initial.N": 4})), 400, "unknown-parameter", "initial.N"),
        ("simulate initial.eps0=0.2", post(sim(**{"initial.eps0": 0.2})), 422, "outside-domain", "initial.eps0"),
        ("simulate initial.eps0=-1", post(sim(**{"initial.eps0": -1})), 400, P, "initial.eps0"),
        ("simulate peaked w=0", post(sim(initial={"modes": "peaked", "n_max": 8, "n0": 3, "w": 0, "eps0": 1e-6})), 400, P, "initial.w"),
        ("simulate power beta=1e5", post(sim(initial={"modes": "power", "n_max": 8, "beta": 1e5, "eps0": 1e-6})), 400, P, "initial.beta"),
        ("simulate spectrum too bent", post(sim(initial={"spectrum": "power", "beta": 2, "Lambda": 1e-6, "qmin": 1})), 422, "outside-domain", "initial"),
        ("simulate spectrum bogus", post(sim(initial={"spectrum": "pink"})), 400, P, "initial.spectrum"),
        ("simulate spectrum Lambda<0", post(sim(initial=dict(free, Lambda=-1))), 400, P, "initial.Lambda"),
        ("simulate table mismatch", post(sim(initial={"spectrum": "table", "q": [1, 2, 3], "eps": [1e-3, 1e-4]})), 400, P, "initial.eps"),
        ("simulate table decreasing q", post(sim(initial={"spectrum": "table", "q": [3, 2, 1], "eps": [1e-3, 1e-4, 1e-5]})), 400, P, "initial.q"),
        ("simulate field bending_modes", post(sim(**{"rod.ends": "free", "rod.L": 20, "rod.M": 40, "initial": {"spectrum": "thermal", "lp": 200, "field": "bending_modes"}, "times": [0.5], "observables": ["w2", "mode_spectrum"], "realisations": 2})), 200, None, None),
        ("simulate field bogus", post(sim(initial=dict(free, field="sines"))), 400, P, "initial.field"),
        ("simulate field number", post(sim(initial=dict(free, field=1))), 400, P, "initial.field"),
        ("simulate field with modes", post(sim(**{"initial.field": "uniform"})), 400, P, "initial.field"),
        ("simulate contour short", post(sim(initial={"contour": [0.0] * 32})), 400, P, "initial.contour"),
        ("simulate contour strings", post(sim(initial={"contour": ["0"] * 33})), 400, P, "initial.contour"),
        ("simulate times []", post(sim(times=[])), 400, P, "times"),
        ("simulate 1001 times", post(sim(times=[1e-3 * (i + 1) for i in range(1001)])), 400, P, "times"),
        ("simulate times decreasing", post(sim(times=[1e-2, 1e-4])), 400, P, "times"),
        ("simulate times negative", post(sim(times=[-1.0])), 400, P, "times"),
        ("simulate times 1e301", post(sim(times=[1e301])), 400, P, "times"),
        ("simulate observables []", post(sim(observables=[])), 400, P, "observables"),
        ("simulate observables bogus", post(sim(observables=["lambda"])), 400, P, "observables"),
        ("simulate phi_mid of before v1", post(sim(observables=["phi_mid"])), 400, P, "observables"),
        ("simulate realisations 0", post(sim(realisations=0)), 400, P, "realisations"),
        ("simulate realisations 1e6+1", post(sim(realisations=1000001)), 400, P, "realisations"),
        ("simulate realisations 2.5", post(sim(realisations=2.5)), 400, P, "realisations"),
        ("simulate seed -1", post(sim(seed=-1)), 400, P, "seed"),
        ("simulate seed 2^53+2", post(sim(seed=9007199254740994)), 400, P, "seed"),
        ("simulate effects bogus", post(sim(effects=["gravity"])), 400, P, "effects"),
        ("simulate effects not a list", post(sim(effects="anisotropy")), 400, P, "effects"),
        ("simulate thermal noise without lp", post(sim(effects=["thermal_noise"])), 400, P, "noise"),
        ("simulate thermal noise", post(sim(**{"rod.ends": "free", "rod.M": 16, "times": [1e-4], "noise": {"lp": 10}})), 200, None, None),
        ("simulate thermal noise, a thermal start's lp", post(sim(**{"rod.ends": "free", "rod.M": 16, "times": [1e-4], "effects": ["thermal_noise"], "initial": {"spectrum": "thermal", "lp": 10}})), 200, None, None),
        ("simulate noise lp=0", post(sim(noise={"lp": 0})), 400, P, "noise.lp"),
        ("simulate noise lp a string", post(sim(noise={"lp": "10"})), 400, P, "noise"),
        ("simulate noise unknown member", post(sim(noise={"lp": 10, "T": 300})), 400, P, "noise"),
        ("simulate noise lp shorter than the rod", post(sim(noise={"lp": 0.5})), 422, "outside-domain", "noise.lp"),
        ("simulate noise with longitudinal bending", post(sim(noise={"lp": 10}, effects=["longitudinal_bending"])), 422, "outside-domain", "effects"),
        ("simulate longitudinal bending", post(sim(effects=["longitudinal_bending"])), 200, None, None),
        ("simulate tol=1e-13", post(sim(tol=1e-13)), 400, P, "tol"),
        ("simulate tol=0.5", post(sim(tol=0.5)), 400, P, "tol"),
        ("simulate theory_tol=1e-16", post(sim(theory_tol=1e-16)), 400, P, "theory_tol"),
        ("simulate integrator unknown", post(sim(integrator="rk4")), 400, P, "integrator"),
        ("simulate integrator not a string", post(sim(integrator=5)), 400, P, "simulate"),
        ("simulate integrator ark5", post(sim(integrator="ark5")), 200, None, None),
        ("simulate theory not a bool", post(sim(theory=1)), 400, P, "simulate"),
        ("simulate max_steps=1", post(sim(max_steps=1)), 422, "not-converged", "max_steps"),
        ("simulate profiles 2e5+", post(sim(**{"rod.M": 100000, "observables": ["tension_profile"], "times": [1e-3 * (i + 1) for i in range(3)]})), 400, P, "observables"),
        ("simulate a million realisations", post(sim(realisations=1000000)), 422, "cost-exceeds-deadline", "realisations"),
        ("simulate M=2^20 x 1000 times", post(sim(**{"rod.M": 1048576, "initial.n_max": 4, "times": [1e-6 * (i + 1) for i in range(1000)]})), 400, P, "times"),
        ("simulate M=2^20", post(sim(**{"rod.M": 1048576, "times": [1e-6]})), 422, "cost-exceeds-deadline", "rod.M"),
    ]


def most_expensive_simulation(port):
    """The most expensive legal simulate request: as many realisations as the
    cost refusal says fit the deadline; answered (a result, or stopped at the
    deadline on a loaded machine) within the deadline + 1 s."""
    body = lambda r: json.dumps(dict(json.loads(sim(realisations=r)), **{"rod": {"L": 1, "M": 256, "ends": "hinged"}})).encode()
    st, h, b, dt = raw(port, request("POST", "/simulate", [JSON], body(1000000)))
    m = re.search(rb"realisations <= (\d+)", b)
    ok(st == 422 and m is not None, f"simulate: the refusal says how many realisations fit ({b[:200]!r})")
    if m is None:
        return None
    fit = int(m.group(1))
    st, h, b, dt = raw(port, request("POST", "/simulate", [JSON], body(fit)))
    slug = json.loads(b).get("type") if st != 200 else None
    print(f"simulate: the most expensive legal request ({fit} realisations, M = 256): {st} {slug or ''} in {dt:.2f} s")
    ok(st == 200 or (st == 422 and slug == "/problems/deadline-exceeded"),
       f"simulate {fit} realisations: a result or the deadline (got {st} {slug})")
    ok(dt <= 3.0 * SLACK, f"simulate {fit} realisations: answered in {dt:.2f} s (deadline 2 s + 1 s)")
    st, h, b, dt = raw(port, request("POST", "/simulate", [JSON], body(2 * fit + 2)))
    ok(st == 422 and b"cost-exceeds-deadline" in b, f"simulate {2 * fit + 2} realisations: refused ({st})")
    return fit, body


def workers_busy(port):
    st, _, b, _ = get(port, "/metrics")
    m = re.search(rb"^buckled_workers_busy (\d+)", b, re.M)
    return int(m.group(1)) if st == 200 and m else -1


def simulation_cancelled(d, fit, body):
    """A simulation whose client leaves stops: the daemon's busy-worker gauge
    with a client that stays (the control: busy while it computes) and after
    a client left (idle within 0.25 s).  The gauge does not depend on how much
    CPU the loaded machine gives the daemon."""
    def start(seed):
        s = socket.socket()
        s.connect(("127.0.0.1", d.port))
        b = json.loads(body(fit))
        b["seed"] = seed  # not cached
        s.sendall(request("POST", "/simulate", [JSON], json.dumps(b).encode()))
        return s
    s = start(101)
    # the control: the gauge shows the run while its client stays (polled
    # from the start, so a quiet machine that runs it in well under a
    # second is still seen computing)
    stay, t0 = workers_busy(d.port), time.monotonic()
    while stay < 1 and time.monotonic() - t0 < 1.0 * SLACK:
        time.sleep(0.01)
        stay = workers_busy(d.port)
    s.settimeout(10)
    try:
        while s.recv(1 << 16):
            pass
    except OSError:
        pass
    s.close()
    s = start(102)
    t1 = time.monotonic()  # leave once the run has started
    while workers_busy(d.port) < 1 and time.monotonic() - t1 < 1.0 * SLACK:
        time.sleep(0.01)
    s.close()
    t0, gone = time.monotonic(), -1
    while time.monotonic() - t0 < 0.25 * SLACK:  # the run itself lasts > 0.5 s more
        gone = workers_busy(d.port)
        if gone == 0:
            break
        time.sleep(0.02)
    dt = time.monotonic() - t0
    print(f"simulate: busy workers with the client staying {stay}; {gone} within {dt:.2f} s "
          f"after the client left")
    ok(stay >= 1 and gone == 0, f"simulate: a client that leaves cancels its simulation "
                                f"(busy {stay} staying, {gone} {dt:.2f} s after leaving)")


def matrix_rows():
    """(name, raw request, status, problem slug or None for a result, param)."""
    rows = []
    # every method on every endpoint
    for ep in GET_EPS:
        for m in ["PUT", "DELETE", "PATCH", "TRACE", "POST"]:
            rows.append((f"{m} /{ep}", request(m, "/" + ep), 405, "method-not-allowed", None))
    for m in ["GET", "PUT", "DELETE", "PATCH"]:
        rows.append((f"{m} /scene", request(m, "/scene"), 405, "method-not-allowed", None))
        rows.append((f"{m} /simulate", request(m, "/simulate"), 405, "method-not-allowed", None))
    for ep in GET_EPS + ["scene", "simulate"]:  # the CORS preflight
        rows.append((f"OPTIONS /{ep}", request("OPTIONS", "/" + ep), 204, None, None))
    # hostile numbers, in every numeric parameter of /alpha and /bulk
    bad_numbers = ["NaN", "nan", "inf", "-inf", "Infinity", "1e309", "-1e309", "0x1p1", "0x10",
                   "", "%202", "2%20", "2,3", "1e", "--1", "+", "1_0", "%EF%BC%92", "%ff",
                   "1e-320", "4.9e-324", "%2", "1..2", "2e3e4", "0b1"]
    # decimal numbers that no double holds: 422, never silently altered (issue 13)
    unrepresentable = {"1e309", "-1e309", "1e-320", "4.9e-324"}
    for v in bad_numbers:
        want = (422, "out-of-range") if v in unrepresentable else (400, P)
        rows.append((f"/alpha?beta={v}", request("GET", f"/alpha?beta={v}"), want[0], want[1], "beta"))
    for key in ["n_max", "tau", "tol", "beta", "n0", "w"]:
        for v in ["NaN", "inf", "1e309", "0x1p3", "4.9e-324"]:
            base = {"spectrum": "peaked", "n_max": "1e6", "n0": "100", "w": "10", "tau": "1e-3"}
            base[key] = v
            q = "&".join(f"{k}={x}" for k, x in base.items())
            # beta does not belong to spectrum=peaked: refused before its value is read
            want = (422, "out-of-range") if v in unrepresentable and key != "beta" else (400, P)
            rows.append((f"/bulk {key}={v}", request("GET", "/bulk?" + q), want[0], want[1], key))
    # keys: empty, repeated, unknown, no '=', percent tricks
    rows += [
        ("empty key", request("GET", "/alpha?=2"), 400, P, None),
        ("key without =", request("GET", "/alpha?beta"), 400, P, None),
        ("repeated key", request("GET", "/alpha?beta=2&beta=2"), 400, "duplicate-parameter", "beta"),
        ("repeated key, other values", request("GET", "/alpha?beta=2&beta=2.5"), 400, "duplicate-parameter", "beta"),
        ("unknown key", request("GET", "/alpha?beta=2&colour=red"), 400, "unknown-parameter", "colour"),
        ("missing key", request("GET", "/alpha"), 400, "missing-parameter", "beta"),
        ("encoded key", request("GET", "/alpha?be%74a=2"), 200, None, None),
        ("encoded =", request("GET", "/alpha?beta%3D2"), 400, P, None),
        ("encoded &", request("GET", "/alpha?beta=2%26tol=1"), 400, P, "beta"),
        ("%00 in the path", request("GET", "/alpha%00junk?beta=2"), 400, "bad-request", None),
        ("%00 in a value", request("GET", "/alpha?beta=2%00junk"), 400, "bad-request", None),
        ("%00 in a key", request("GET", "/alpha?be%00ta=2"), 400, "bad-request", None),
        ("empty segments", request("GET", "/alpha?&&beta=2&&"), 200, None, None),
        ("'+' as space", request("GET", "/alpha?beta=+2"), 400, P, "beta"),
        ("65 arguments", request("GET", "/alpha?" + "&".join(["beta=2"] * 65)), 414,
         "uri-too-long", None),
        ("461 arguments", request("GET", "/alpha?" + "beta=2&" * 461), 414, "uri-too-long", None),
        ("5000 empty arguments", request("GET", "/alpha?" + "&" * 5000), 414, "uri-too-long",
         None),
        ("80 KiB target", request("GET", "/profile?type=II&beta=2&xi=" + "1.5," * 20480 + "1"),
         414, "uri-too-long", None),
        ("10001 list values", request("GET", "/profile?type=II&beta=2&xi=" + "1," * 10000 + "1"),
         400, P, "xi"),
        ("unknown path", request("GET", "/nope"), 404, "not-found", None),
        ("dot-dot path", request("GET", "/..%2f..%2fetc%2fpasswd"), 404, "not-found", None),
    ]
    # expensive requests per endpoint: each is answered (result, tolerance, or deadline)
    grid = "tau_min=1e-10&tau_max=1&n=100000"
    rows += [
        ("bulk flat N=1e300 tol=1e-15", request("GET", "/bulk?spectrum=flat&n_max=1e300&tau=1e-300,1e300&tol=1e-15"), 422, "tolerance-not-met", "tol"),
        ("bulk power -10 N=1e300 tol=1e-15", request("GET", "/bulk?spectrum=power&beta=-10&n_max=1e300&tau=1e-12,1&tol=1e-15"), 422, "tolerance-not-met", "tol"),
        ("bulk power 10 N=1e300 tol=1e-15", request("GET", "/bulk?spectrum=power&beta=10&n_max=1e300&tau=1e-12,1&tol=1e-15"), 422, "tolerance-not-met", "tol"),
        ("bulk peaked n0=w=2^53+1 tol=1e-15", request("GET", "/bulk?spectrum=peaked&n_max=1e300&n0=9007199254740993&w=9007199254740993&tau=1e-12,1&tol=1e-15"), 422, "tolerance-not-met", "tol"),
        ("bulk peaked 1e20/1e16/1e16 (froze)", request("GET", "/bulk?spectrum=peaked&n_max=1e20&n0=1e16&w=1e16&tau=1e-12,1"), 200, None, None),
        ("bulk peaked 1e300/1e15/1e15 (froze)", request("GET", "/bulk?spectrum=peaked&n_max=1e300&n0=1e15&w=1e15&tau=1e-65"), 200, None, None),
        ("modes peaked 1e20/1e16/1e16 (froze)", request("GET", "/modes?spectrum=peaked&n_max=1e20&n0=1e16&w=1e16&tau=1e-12"), 200, None, None),
        ("modes peaked n0=1e300", request("GET", "/modes?spectrum=peaked&n_max=1e300&n0=1e300&w=1e299&tau=1e-12"), 422, "out-of-range", "tau"),
        ("modes peaked n0=2^53 w=0.5", request("GET", "/modes?spectrum=peaked&n_max=1e300&n0=9007199254740992&w=0.5&tau=1e-3"), 200, None, None),
        # the largest legal grids take 0.7-1.6 s on an idle 2-core machine and
        # longer under load or a sanitizer: a result or the deadline, either
        # within it (+ 1 s), depending on the machine
        ("bulk flat 100000 taus", request("GET", "/bulk?spectrum=flat&n_max=1e20&tol=1e-12&" + grid), [(200, None, None), (422, "deadline-exceeded", "tau")], None, None),
        ("bulk power 100000 taus", request("GET", "/bulk?spectrum=power&beta=0.5&n_max=1e300&tol=1e-12&" + grid), [(422, "tolerance-not-met", "tol"), (422, "deadline-exceeded", "tau")], None, None),
        ("bulk peaked 100000 taus", request("GET", "/bulk?spectrum=peaked&n_max=1e300&n0=1e15&w=1e15&tol=1e-12&" + grid), [(200, None, None), (422, "deadline-exceeded", "tau")], None, None),
        ("profile n=100000 tol=1e-15", request("GET", "/profile?type=II&beta=2&n=100000&xi_max=10&tol=1e-15"), 422, "tolerance-not-met", "tol"),
        ("profile n=100001", request("GET", "/profile?type=II&beta=2&n=100001&xi_max=10"), 400, P, "n"),
        ("alpha/curve n=10000 tol=1e-15", request("GET", "/alpha/curve?n=10000&tol=1e-15"), 422, "tolerance-not-met", "tol"),
        ("alpha beta=1+eps tol=1e-15", request("GET", "/alpha?beta=1.0000000000000002&tol=1e-15"), 422, "out-of-range", "beta"),
        ("alpha tol=1e-16", request("GET", "/alpha?beta=2&tol=1e-16"), 400, P, "tol"),
        # the library's finite-number guard (api.c), not a solver status: reported to #10
        ("tension thermal L=1e300 (spectrum, energetics null)", request("GET", "/tension?spectrum=thermal&lp=1&L=1e300&tau=1e300&n=2"), 200, None, None),
        ("tension thermal L=1e10", request("GET", "/tension?spectrum=thermal&lp=1&L=1e10&tau=1e10&n=2"), 200, None, None),
        ("tension lp=1e-300", request("GET", "/tension?spectrum=thermal&lp=1e-300&L=1&tau=1e-300&n=2"), 200, None, None),
        ("amplification no alpha", request("GET", "/amplification?n=100000"), 400, "missing-parameter", "alpha"),
    ]
    # framing
    rows += [
        ("two Host headers", b"GET /healthz HTTP/1.1\r\nHost: a\r\nHost: b\r\n\r\n", 400, "bad-request", None),
        ("no Host on HTTP/1.1", b"GET /healthz HTTP/1.1\r\nConnection: close\r\n\r\n", 400, "bad-request", None),
        ("no Host on HTTP/1.0", b"GET /healthz HTTP/1.0\r\n\r\n", 200, None, None),
        ("Content-Length 0 and 44", request("POST", "/scene", [JSON, "Content-Length: 0", "Content-Length: 44"], b"{}"), 400, "bad-request", None),
        ("Content-Length twice, equal", request("POST", "/scene", [JSON, "Content-Length: 2", "Content-Length: 2"], b"{}"), 400, "bad-request", None),
        ("Content-Length with chunked", request("POST", "/scene", [JSON, "Content-Length: 5", "Transfer-Encoding: chunked"], b"0\r\n\r\n"), 400, "bad-request", None),
        ("header block 9 KiB", request("GET", "/healthz", ["X-Big: " + "a" * 9000]), 431, "header-fields-too-large", None),
        ("header block 60 KiB", request("GET", "/healthz", ["X-Big: " + "a" * 60000]), 431, "header-fields-too-large", None),
        ("101 header fields", request("GET", "/healthz", [f"X-{i}: 1" for i in range(101)]), 431, "header-fields-too-large", None),
        ("GET with a body", request("GET", "/alpha?beta=2", [], b"beta=3"), 413, "payload-too-large", None),
        # the gate (src/server/gate.c, head.c): what libmicrohttpd would
        # answer with its own HTML page, or accept leniently
        ("Content-Length -1", request("GET", "/healthz", ["Content-Length: -1"]), 400, "bad-request", None),
        ("Content-Length abc", request("POST", "/scene", [JSON, "Content-Length: abc"], b""), 400, "bad-request", None),
        ("Content-Length 1e3", request("POST", "/scene", [JSON, "Content-Length: 1e3"], b""), 400, "bad-request", None),
        ("Content-Length +5", request("POST", "/scene", [JSON, "Content-Length: +5"], b"{}"), 400, "bad-request", None),
        ("Content-Length '2, 2'", request("POST", "/scene", [JSON, "Content-Length: 2, 2"], b"{}"), 400, "bad-request", None),
        ("Content-Length empty", request("POST", "/scene", [JSON, "Content-Length: "], b""), 400, "bad-request", None),
        ("Content-Length 2^64", request("POST", "/scene", [JSON, "Content-Length: 18446744073709551616"], b""), 413, "payload-too-large", None),
        ("Content-Length 10^30", request("GET", "/healthz", ["Content-Length: " + "9" * 30]), 413, "payload-too-large", None),
        ("bare LF everywhere", b"GET /healthz HTTP/1.1\nHost: x\n\n", 400, "bad-request", None),
        ("bare LF after the request line", b"GET /healthz HTTP/1.1\nHost: x\r\n\r\n", 400, "bad-request", None),
        ("bare LF in a header", b"GET /healthz HTTP/1.1\r\nHost: x\nX: y\r\n\r\n", 400, "bad-request", None),
        ("bare LF ending the head", b"GET /healthz HTTP/1.1\r\nHost: x\r\n\n", 400, "bad-request", None),
        ("bare CR in a header", b"GET /healthz HTTP/1.1\r\nHost: x\rX: y\r\n\r\n", 400, "bad-request", None),
        ("obs-fold (space)", request("GET", "/healthz", ["X-A: 1", " folded"]), 400, "bad-request", None),
        ("obs-fold (tab)", request("GET", "/healthz", ["X-A: 1", "\tfolded"]), 400, "bad-request", None),
        ("obs-fold of Host", b"GET /healthz HTTP/1.1\r\nHost:\r\n 127.0.0.1\r\n\r\n", 400, "bad-request", None),
        ("header without colon", request("GET", "/healthz", ["NoColonHere"]), 400, "bad-request", None),
        ("space before colon", request("GET", "/healthz", ["X-A : 1"]), 400, "bad-request", None),
        ("empty header name", request("GET", "/healthz", [": 1"]), 400, "bad-request", None),
        ("NUL in a header value", request("GET", "/healthz", ["X-A: 1\x002"]), 400, "bad-request", None),
        ("DEL in a header value", request("GET", "/healthz", ["X-A: 1\x7f"]), 400, "bad-request", None),
        ("NUL in the target", b"GET /healthz\x00 HTTP/1.1\r\nHost: x\r\n\r\n", 400, "bad-request", None),
        ("two spaces in the request line", b"GET  /healthz HTTP/1.1\r\nHost: x\r\n\r\n", 400, "bad-request", None),
        ("method with @", b"G@T /healthz HTTP/1.1\r\nHost: x\r\n\r\n", 400, "bad-request", None),
        ("HTTP/0.9 request line", b"GET /healthz\r\n\r\n", 400, "bad-request", None),
        ("lower-case http/1.1", b"GET /healthz http/1.1\r\nHost: x\r\n\r\n", 400, "bad-request", None),
        ("HTTP/2.0", b"GET /healthz HTTP/2.0\r\nHost: x\r\n\r\n", 505, "http-version-not-supported", None),
        ("HTTP/1.2", b"GET /healthz HTTP/1.2\r\nHost: x\r\n\r\n", 505, "http-version-not-supported", None),
        ("HTTP/3.0", b"GET /healthz HTTP/3.0\r\nHost: x\r\n\r\n", 505, "http-version-not-supported", None),
        ("empty lines before the request", b"\r\n\r\n" + request("GET", "/healthz"), 200, None, None),
        ("Transfer-Encoding gzip", request("POST", "/scene", [JSON, "Transfer-Encoding: gzip"], b"{}"), 501, "not-implemented", None),
        ("Transfer-Encoding gzip, chunked", request("POST", "/scene", [JSON, "Transfer-Encoding: gzip, chunked"], b"0\r\n\r\n"), 501, "not-implemented", None),
        ("Transfer-Encoding identity", request("GET", "/healthz", ["Transfer-Encoding: identity"]), 501, "not-implemented", None),
        ("request line 200 KiB", request("GET", "/alpha?beta=" + "2" * 204800), 414, "uri-too-long", None),
        ("request line 1 MiB", request("GET", "/alpha?beta=" + "2" * 1048576), 414, "uri-too-long", None),
        ("header block 200 KiB", request("GET", "/healthz", ["X-Big: " + "a" * 204800]), 431, "header-fields-too-large", None),
        ("2000 small headers (100 KiB)", request("GET", "/healthz", [f"X-{i}: " + "a" * 40 for i in range(2000)]), 431, "header-fields-too-large", None),
        ("GET chunked body", request("GET", "/healthz", ["Transfer-Encoding: chunked"], b"3\r\nabc\r\n0\r\n\r\n"), 413, "payload-too-large", None),
    ]
    # POST /scene: media type, query, bodies
    deep = b"[" * 10000 + b"]" * 10000
    rows += [
        ("scene ok", request("POST", "/scene", [JSON], scene()), 200, None, None),
        ("scene charset", request("POST", "/scene", ["Content-Type: application/json; charset=utf-8"], scene()), 200, None, None),
        ("scene text/plain", request("POST", "/scene", ["Content-Type: text/plain"], scene()), 415, "unsupported-media-type", None),
        ("scene form", request("POST", "/scene", ["Content-Type: application/x-www-form-urlencoded"], scene()), 415, "unsupported-media-type", None),
        ("scene no type", request("POST", "/scene", [], scene()), 415, "unsupported-media-type", None),
        ("scene application/jsonx", request("POST", "/scene", ["Content-Type: application/jsonx"], scene()), 415, "unsupported-media-type", None),
        ("scene query", request("POST", "/scene?debug=1", [JSON], scene()), 400, P, "debug"),
        ("scene chunked", request("POST", "/scene", [JSON, "Transfer-Encoding: chunked"], b"%x\r\n" % len(scene()) + scene() + b"\r\n0\r\n\r\n"), 200, None, None),
        ("scene Expect 100", request("POST", "/scene", [JSON, "Expect: 100-continue"], scene()), 200, None, None),
        ("scene malformed", request("POST", "/scene", [JSON], b'{"rod": '), 400, "malformed-body", None),
        ("scene 10k deep", request("POST", "/scene", [JSON], deep), 400, "malformed-body", None),
        ("scene NaN", request("POST", "/scene", [JSON], scene().replace(b"293.15", b"NaN")), 400, "malformed-body", None),
        ("scene 1e999", request("POST", "/scene", [JSON], scene().replace(b"293.15", b"1e999")), 400, "malformed-body", None),
        ("scene 2 MiB announced", request("POST", "/scene", [JSON, "Content-Length: 2097152"], b""), 413, "payload-too-large", None),
        ("scene unknown member", request("POST", "/scene", [JSON], scene(colour="red")), 400, "unknown-parameter", "colour"),
        ("scene rod.L=1e-5 n=50 (clamp)", request("POST", "/scene", [JSON], scene(**{"rod.L": 1e-5, "n": 50, "observables": ["tension_profile"]})), 200, None, None),
        ("scene n=100000 x 40 times", request("POST", "/scene", [JSON], scene(n=100000, times=[1e-3 * (i + 1) for i in range(40)], observables=["tension_profile"])), 400, P, "n"),
        ("scene n=100001", request("POST", "/scene", [JSON], scene(n=100001)), 400, P, "n"),
        ("scene 10001 times", request("POST", "/scene", [JSON], scene(times=[1.0] * 10001)), 400, P, "times"),
        ("scene negative time", request("POST", "/scene", [JSON], scene(times=[-1.0])), 400, P, "times"),
        ("scene rod.L=0", request("POST", "/scene", [JSON], scene(**{"rod.L": 0})), 400, P, "rod.L"),
        ("scene rod.L=1e-320", request("POST", "/scene", [JSON], scene(**{"rod.L": 1e-320})), 422, "out-of-range", "times"),
        ("scene tol=1e-16", request("POST", "/scene", [JSON], scene(tol=1e-16)), 400, P, "tol"),
        ("scene n=21.5", request("POST", "/scene", [JSON], scene(n=21.5)), 400, P, "n"),
        ("scene duplicate member", request("POST", "/scene", [JSON], scene()[:-1] + b', "tol": 1e-6}'), 400, "malformed-body", None),
        ("scene verify bogus", request("POST", "/scene", [JSON], scene(verify="simulated")), 400, P, "verify"),
        ("scene verify number", request("POST", "/scene", [JSON], scene(verify=1)), 400, P, "verify"),
        ("scene verify member", request("POST", "/scene", [JSON], scene(verify={"method": "simulate", "M": 8})), 400, "unknown-parameter", "verify.M"),
        ("scene verify realisations 0", request("POST", "/scene", [JSON], scene(verify={"method": "simulate", "realisations": 0})), 400, P, "verify.realisations"),
        ("scene verify seed -1", request("POST", "/scene", [JSON], scene(verify={"method": "simulate", "seed": -1})), 400, P, "verify.seed"),
        ("scene verify tol 1", request("POST", "/scene", [JSON], scene(verify={"method": "simulate", "tol": 1})), 400, P, "verify.tol"),
        # the actin scene's verification costs ~12 s per 8 realisations: fitted to
        # the deadline (fewer realisations, or none with a reason), or stopped at it
        ("scene verify, actin", request("POST", "/scene", [JSON], scene(**{"rod.d": 7e-9, "verify": "simulate"})), [(200, None, None), (422, "deadline-exceeded", "verify.realisations")], None, None),
    ]
    return rows + simulate_rows()


# ---- later requests on a connection, and chunk framing --------------------
# The gate relays every byte (src/server/gate.c): the second and later heads
# of a kept-alive or pipelined connection and the framing of chunked bodies
# are screened like a first head, so libmicrohttpd's HTML never answers.
def keep(target="/healthz", close=False):
    """A clean request that keeps the connection open (or the last one)."""
    return (b"GET " + v1(target).encode() + b" HTTP/1.1\r\nHost: 127.0.0.1\r\n" +
            (b"Connection: close\r\n" if close else b"") + b"\r\n")


def chunked(body_framing, extra=()):
    """POST /scene whose chunked body is body_framing, kept alive."""
    h = b"".join(x.encode() + b"\r\n" for x in extra)
    return (b"POST /v1/scene HTTP/1.1\r\nHost: 127.0.0.1\r\n" + JSON.encode() + b"\r\n"
            b"Transfer-Encoding: chunked\r\n" + h + b"\r\n" + body_framing)


def in_chunks(body, ext=b"", trailer=b""):
    """body as two well-formed chunks, then the last chunk."""
    a, b = body[:7], body[7:]
    return (b"%x" % len(a) + ext + b"\r\n" + a + b"\r\n" + b"%x\r\n" % len(b) + b + b"\r\n" +
            b"0\r\n" + trailer + b"\r\n")


def keepalive_rows():
    """(name, [what to send, in turns], [statuses of every answer], slug of the last)."""
    sc = scene()
    bad_heads = [
        ("Content-Length -1", b"GET /healthz HTTP/1.1\r\nHost: x\r\nContent-Length: -1\r\n\r\n", 400, "bad-request"),
        ("bare LF", b"GET /healthz HTTP/1.1\nHost: x\n\n", 400, "bad-request"),
        ("obs-fold", b"GET /healthz HTTP/1.1\r\nHost: x\r\nX-A: 1\r\n folded\r\n\r\n", 400, "bad-request"),
        ("header without colon", b"GET /healthz HTTP/1.1\r\nHost: x\r\nNoColon\r\n\r\n", 400, "bad-request"),
        ("HTTP/2.0", b"GET /healthz HTTP/2.0\r\nHost: x\r\n\r\n", 505, "http-version-not-supported"),
        ("Transfer-Encoding gzip", b"POST /v1/scene HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: gzip\r\n\r\n", 501, "not-implemented"),
        ("Content-Length and chunked", b"POST /v1/scene HTTP/1.1\r\nHost: x\r\nContent-Length: 5\r\nTransfer-Encoding: chunked\r\n\r\n0\r\n\r\n", 400, "bad-request"),
        ("two Content-Length", b"POST /v1/scene HTTP/1.1\r\nHost: x\r\nContent-Length: 0\r\nContent-Length: 2\r\n\r\n{}", 400, "bad-request"),
        ("head of 200 KiB", b"GET /healthz HTTP/1.1\r\nHost: x\r\nX-Big: " + b"a" * 204800 + b"\r\n\r\n", 431, "header-fields-too-large"),
        ("request line of 200 KiB", b"GET /v1/alpha?beta=" + b"2" * 204800 + b" HTTP/1.1\r\nHost: x\r\n\r\n", 414, "uri-too-long"),
    ]
    rows = []
    for name, bad, st, slug in bad_heads:
        rows.append((f"keep-alive, 2nd request: {name}", [keep(), bad], [200, st], slug))
        rows.append((f"pipelined, 3rd request: {name}", [keep() + keep("/alpha?beta=2") + bad], [200, 200, st], slug))
    bad_chunks = [
        ("chunk size not hex", b"zz\r\n{}\r\n0\r\n\r\n", 400, "bad-request"),
        ("space after the chunk size", b"2 \r\n{}\r\n0\r\n\r\n", 400, "bad-request"),
        ("bare LF after the chunk size", b"2\n{}\r\n0\r\n\r\n", 400, "bad-request"),
        ("no CRLF after the chunk data", b"2\r\n{}0\r\n\r\n", 400, "bad-request"),
        ("bare LF after the chunk data", b"2\r\n{}\n0\r\n\r\n", 400, "bad-request"),
        ("chunk extension of 2000 bytes", b"2;" + b"e" * 2000 + b"\r\n{}\r\n0\r\n\r\n", 400, "bad-request"),
        ("control byte in a chunk extension", b"2;a\x01b\r\n{}\r\n0\r\n\r\n", 400, "bad-request"),
        ("chunk size of 17 hex digits", b"1" * 17 + b"\r\n{}\r\n0\r\n\r\n", 413, "payload-too-large"),
        ("chunk size 2^63", b"8000000000000000\r\n{}\r\n0\r\n\r\n", 413, "payload-too-large"),
        ("negative chunk size", b"-2\r\n{}\r\n0\r\n\r\n", 400, "bad-request"),
        ("bad framing after a good chunk", b"7\r\n" + sc[:7] + b"\r\nxyz\r\n", 400, "bad-request"),
        ("trailer with bare LF", b"2\r\n{}\r\n0\r\nX-T: 1\n\r\n", 400, "bad-request"),
        ("trailer obs-fold", b"2\r\n{}\r\n0\r\nX-T: 1\r\n more\r\n\r\n", 400, "bad-request"),
        ("Content-Length in the trailer", b"2\r\n{}\r\n0\r\nContent-Length: 9\r\n\r\n", 400, "bad-request"),
        ("trailer of 5 KiB", b"2\r\n{}\r\n0\r\nX-T: " + b"t" * 5000 + b"\r\n\r\n", 431, "header-fields-too-large"),
    ]
    for name, framing, st, slug in bad_chunks:
        rows.append((f"chunked body: {name}", [chunked(framing)], [st], slug))
        rows.append((f"keep-alive, 2nd request's chunked body: {name}", [keep(), chunked(framing)], [200, st], slug))
    good = [
        ("two chunks", in_chunks(sc)),
        ("a chunk extension", in_chunks(sc, ext=b";name=value;flag")),
        ("a trailer field", in_chunks(sc, trailer=b"X-Trailer: 1\r\n")),
        ("hex size in capitals with leading zeros", b"%04X\r\n" % len(sc) + sc + b"\r\n000\r\n\r\n"),
    ]
    for name, framing in good:
        rows.append((f"chunked body: {name} (accepted)", [chunked(framing), keep(close=True)], [200, 200], None))
    rows.append(("keep-alive: three good requests, chunked between",
                 [keep(), chunked(in_chunks(sc)), keep("/alpha?beta=2", close=True)], [200, 200, 200], None))
    rows.append(("pipelined: five good requests, chunked among them",
                 [keep() + chunked(in_chunks(sc)) + keep("/alpha?beta=2") + chunked(in_chunks(sc, ext=b";x")) +
                  keep(close=True)], [200] * 5, None))
    rows.append(("pipelined: good, bad, good (the third is not answered)",
                 [keep() + b"GET /healthz HTTP/1.1\nHost: x\n\n" + keep()], [200, 400], "bad-request"))
    return rows


def parse_all(data):
    """Every response in data: [(status, headers, body)], 100 Continue skipped."""
    out = []
    while data.startswith(b"HTTP/"):
        head, sep, rest = data.partition(b"\r\n\r\n")
        st, h, _ = parse(head + sep)
        if st == 100:
            data = rest
            continue
        n = int(h.get("content-length", "0"))
        out.append((st, h, rest[:n]))
        data = rest[n:]
    return out, data


def converse(port, turns, timeout=10.0):
    """Send each turn on one connection; after each but the last, read one
    answer; then read until the server closes.  (answers, leftover bytes)."""
    s = socket.create_connection(("127.0.0.1", port))
    s.settimeout(timeout)
    data = b""
    try:
        for i, t in enumerate(turns):
            s.sendall(t)
            while i < len(turns) - 1 and len(parse_all(data)[0]) <= i:
                d = s.recv(1 << 20)
                if not d:
                    break
                data += d
        while True:
            d = s.recv(1 << 20)
            if not d:
                break
            data += d
    except (socket.timeout, ConnectionResetError, BrokenPipeError):
        pass
    s.close()
    return parse_all(data)


def check_keepalive(d):
    rows = keepalive_rows()
    for name, turns, want, slug in rows:
        t0 = time.monotonic()
        answers, rest = converse(d.port, turns, timeout=5.0 * SLACK)
        dt = time.monotonic() - t0
        got = [a[0] for a in answers]
        ok(got == want, f"{name}: statuses {want} (got {got}, left {rest[:120]!r})")
        ok(rest == b"", f"{name}: nothing but whole answers (left {rest[:120]!r})")
        ok(all(b"<html" not in a[2].lower() for a in answers), f"{name}: no HTML page")
        ok(dt <= 3.0 * SLACK, f"{name}: answered in {dt:.2f} s")
        if answers and slug:
            st, h, b = answers[-1]
            ok(h.get("content-type") == "application/problem+json",
               f"{name}: problem+json (got {h.get('content-type')})")
            try:
                j = json.loads(b)
            except ValueError:
                j = {}
            ok(j.get("type") == "/problems/" + slug and j.get("status") == want[-1],
               f"{name}: type /problems/{slug} (got {j.get('type')})")
            ok(h.get("access-control-allow-origin") == "*" and h.get("cache-control") == "no-store",
               f"{name}: CORS and no-store on the problem")
        hs, _, _, hdt = get(d.port, "/healthz")
        ok(hs == 200 and hdt < 1.0 * SLACK, f"{name}: /healthz right after: {hs} in {hdt:.3f} s")
    return len(rows)


def group_matrix(exe):
    d = Daemon(exe, "--deadline", "2")
    try:
        rows = matrix_rows()
        ok(len(rows) >= 200, f"matrix: {len(rows)} requests (at least 200)")
        worst = 0.0
        for name, data, want, slug, param in rows:
            st, h, b, dt = raw(d.port, data)
            worst = max(worst, dt)
            if isinstance(want, list):
                # outcomes that depend on the machine's speed: take the one
                # whose problem type came back (or the result)
                try:
                    jt = json.loads(b).get("type", "") if st != 200 else ""
                except ValueError:
                    jt = ""
                pick = [w for w in want if w[0] == st and (w[1] is None or "/problems/" + w[1] == jt)]
                want, slug, param = pick[0] if pick else want[0]
            ok(st == want, f"{name}: status {want} (got {st}: {b[:160]!r})")
            # the deadline bounds the computation and the encoding of its
            # body (src/api/api.c bkp_json_dump polls the hook): every
            # answer, the 15 MB bodies of the 100 000-point grids included
            ok(dt <= 3.0 * SLACK, f"{name}: answered in {dt:.2f} s (deadline 2 s + 1 s)")
            if slug is None:
                ok(st != 200 or h.get("content-type", "").startswith(("application/json", "text/", "application/yaml")),
                   f"{name}: a result ({h.get('content-type')})")
            else:
                ok(h.get("content-type") == "application/problem+json",
                   f"{name}: problem+json (got {h.get('content-type')})")
                try:
                    j = json.loads(b)
                except ValueError:
                    j = {}
                ok(j.get("type") == "/problems/" + slug and j.get("status") == want,
                   f"{name}: type /problems/{slug} (got {j.get('type')})")
                ok(j.get("param") == param, f"{name}: param {param} (got {j.get('param')})")
                ok(h.get("access-control-allow-origin") == "*",
                   f"{name}: CORS header on the problem (got {h.get('access-control-allow-origin')})")
                ok(h.get("cache-control") == "no-store" or (want == 422 and slug != "deadline-exceeded"),
                   f"{name}: Cache-Control no-store (got {h.get('cache-control')})")
            hs, _, hb, hdt = get(d.port, "/healthz")
            ok(hs == 200 and hdt < 1.0 * SLACK, f"{name}: /healthz right after: {hs} in {hdt:.3f} s")
        print(f"matrix: {len(rows)} requests, slowest answer {worst:.2f} s")
        print(f"matrix: {check_keepalive(d)} kept-alive, pipelined and chunked conversations")
        fit = most_expensive_simulation(d.port)
        if fit:
            simulation_cancelled(d, *fit)
    finally:
        ok(d.stop() == 0, "matrix: SIGTERM -> exit 0")


def group_thresholds(exe):
    d = Daemon(exe)
    try:
        slow = 0.0
        for n in [10, 20, 50, 63, 64, 65, 100, 200, 455, 456, 459, 460, 461, 500, 1000, 2000, 5000]:
            st, h, b, dt = get(d.port, "/alpha?" + "&".join(["beta=2"] * n))
            want = 400 if n <= 64 else 414  # repeated key, or too many arguments
            ok(st == want and h.get("content-type") == "application/problem+json",
               f"{n} arguments: {want} problem (got {st} {h.get('content-type')})")
            ok(dt < 0.1 * SLACK, f"{n} arguments: {dt * 1e3:.1f} ms (< 100 ms)")
            slow = max(slow, dt)
        for kib in [1, 2, 4, 8, 16, 31, 32, 33, 48, 63, 64]:
            n = kib * 1024
            t = "/v1/profile?type=II&beta=2&xi="
            t += "1," * ((n - len(t)) // 2)
            t = t[:n - 1] + "1"
            st, h, b, dt = get(d.port, t)
            ct = h.get("content-type", "")
            # up to 10000 values the list is valid (a result); more: 400 naming xi
            ok(st in (200, 400) and (st == 200 or ct == "application/problem+json"),
               f"{kib} KiB target: a result or a problem (got {st} {ct})")
            if st == 400:
                ok(json.loads(b).get("param") == "xi", f"{kib} KiB target: param xi")
            ok(dt < 0.1 * SLACK or st == 200, f"{kib} KiB target: {dt * 1e3:.1f} ms (< 100 ms)")
            slow = max(slow, dt if st != 200 else 0)
        for kib in [65, 80, 100]:
            st, h, b, dt = get(d.port, "/alpha?beta=" + "2" * (kib * 1024))
            ok(st == 414 and h.get("content-type") == "application/problem+json" and dt < 0.1 * SLACK,
               f"{kib} KiB target: 414 problem in {dt * 1e3:.1f} ms (got {st})")
        print(f"thresholds: slowest refusal {slow * 1e3:.1f} ms")
        hs, _, _, _ = get(d.port, "/healthz")
        ok(hs == 200, "thresholds: /healthz after the sweeps")
    finally:
        ok(d.stop() == 0, "thresholds: SIGTERM -> exit 0 (no leak under LeakSanitizer)")


def group_dos(exe):
    d = Daemon(exe, "--header-timeout", "2")
    socks = []
    try:
        for i in range(900):
            s = socket.socket()
            s.setblocking(True)
            s.bind(("127.0.0.2", 0))
            try:
                s.connect(("127.0.0.1", d.port))
                s.send(b"GET /healthz HTTP/1.1\r\n" if i % 2 else b"G")
            except OSError:
                pass
            socks.append(s)
        lat = []
        t_end = time.monotonic() + 4.0
        while time.monotonic() < t_end:
            st, _, _, dt = get(d.port, "/alpha?beta=2")
            ok(st == 200, f"dos: 127.0.0.1 gets 200 (got {st})")
            lat.append(dt)
            for s in socks[:50]:  # trickle a header byte
                try:
                    s.send(b"X")
                except OSError:
                    pass
        lat.sort()
        p99 = lat[int(0.99 * (len(lat) - 1))]
        print(f"dos: {len(lat)} requests from 127.0.0.1 beside 900 slow sockets from 127.0.0.2: "
              f"p50 {lat[len(lat) // 2] * 1e3:.1f} ms, p99 {p99 * 1e3:.1f} ms, max {lat[-1] * 1e3:.1f} ms")
        ok(p99 <= 0.1 * SLACK, f"dos: p99 {p99 * 1e3:.1f} ms <= 100 ms")
        # the header deadline (2 s) has cut every slow socket by now
        alive = 0
        for s in socks:
            s.settimeout(0.01)
            try:
                alive += s.recv(1) != b""
            except socket.timeout:
                alive += 1
            except OSError:
                pass
        ok(alive == 0, f"dos: {alive} of 900 slow sockets still open after the header deadline")
    finally:
        for s in socks:
            s.close()
        ok(d.stop() == 0, "dos: SIGTERM -> exit 0")
    dos_descriptors(exe)


def dos_descriptors(exe):
    """Out of file descriptors (RLIMIT_NOFILE 64, 100 idle sockets): the
    accept loop pauses instead of spinning on EMFILE, and serves again once
    the sockets close."""
    import resource

    class Limited(Daemon):
        def __init__(self):
            lim = lambda: resource.setrlimit(resource.RLIMIT_NOFILE, (64, 64))
            self.p = subprocess.Popen([exe, "--port", "0", "--no-access-log", "--per-client", "256",
                                       "--header-timeout", "30"],
                                      stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                      preexec_fn=lim)
            line = self.p.stdout.readline()
            self.port = int(re.search(r":(\d+)$", line.strip()).group(1))

    d = Limited()
    socks = []
    try:
        for _ in range(100):
            s = socket.socket()
            s.bind(("127.0.0.2", 0))
            s.setblocking(False)
            try:
                s.connect(("127.0.0.1", d.port))
            except BlockingIOError:
                pass
            socks.append(s)
        time.sleep(0.5)
        cpu0 = cpu_seconds(d.p.pid)
        time.sleep(1.0)
        cpu = cpu_seconds(d.p.pid) - cpu0
        ok(cpu < 0.1 * SLACK, f"dos: out of descriptors, {cpu:.2f} s CPU in 1 s (no spinning)")
        for s in socks:
            s.close()
        socks = []
        st = 0
        for _ in range(50):
            try:
                st = get(d.port, "/healthz", timeout=2)[0]
            except OSError:
                st = 0
            if st == 200:
                break
            time.sleep(0.1)
        ok(st == 200, f"dos: /healthz 200 once the descriptors are free (got {st})")
    finally:
        for s in socks:
            s.close()
        ok(d.stop() == 0, "dos: descriptors: SIGTERM -> exit 0")


HEAVY = "/v1/bulk?spectrum=power&beta=0.5&n_max=1e300&tol=1e-12&tau_min=1e-10&tau_max=1&n="


def group_saturate(exe):
    d = Daemon(exe, "--workers", "2", "--queue", "4", "--deadline", "3", "--per-client", "256")
    try:
        get(d.port, "/alpha?beta=2")  # cached from now on
        results = []

        def heavy(i):
            results.append(get(d.port, HEAVY + str(99000 + i), timeout=20))

        th = [threading.Thread(target=heavy, args=(i,)) for i in range(12)]
        for t in th:
            t.start()
        time.sleep(0.2)
        lat = []
        t_end = time.monotonic() + 2.0
        while time.monotonic() < t_end:
            for target in ["/healthz", "/alpha?beta=2"]:
                st, h, _, dt = get(d.port, target)
                ok(st == 200, f"saturate: {target} 200 while the workers are busy (got {st})")
                lat.append(dt)
        for t in th:
            t.join()
        lat.sort()
        p99 = lat[int(0.99 * (len(lat) - 1))]
        print(f"saturate: {len(lat)} /healthz and cached requests with 2 workers busy and the queue "
              f"full: p50 {lat[len(lat) // 2] * 1e3:.1f} ms, p99 {p99 * 1e3:.1f} ms")
        ok(p99 <= 0.05 * SLACK, f"saturate: p99 {p99 * 1e3:.1f} ms <= 50 ms")
        sts = sorted(r[0] for r in results)
        n503 = sts.count(503)
        n422 = sts.count(422)
        # a 422 is the deadline, or (when a worker gets enough of the CPU to
        # finish inside it) the domain answer of this request: its
        # tolerance cannot be met, cacheable like any domain error
        def slug(r):
            try:
                return json.loads(r[2]).get("type", "").rsplit("/", 1)[-1]
            except ValueError:
                return ""
        kinds = sorted(set(slug(r) for r in results if r[0] == 422))
        ok(n503 >= 1 and n503 + n422 == 12 and
           set(kinds) <= {"deadline-exceeded", "tolerance-not-met"},
           f"saturate: 12 heavy requests: {n422} 422 ({kinds}), {n503} 503 (queue full): {sts}")
        ok(all(r[0] != 503 or r[1].get("retry-after") == "1" for r in results),
           "saturate: every 503 has Retry-After")
        # load-dependent answers are stored by nobody (nginx would keep a
        # public 422 for max-age)
        load_dep = [r for r in results if r[0] == 503 or slug(r) == "deadline-exceeded"]
        ok(len(load_dep) >= 1 and all(r[1].get("cache-control") == "no-store" for r in load_dep),
           f"saturate: every deadline 422 and 503 is no-store "
           f"({sorted(set(r[1].get('cache-control') for r in load_dep))})")
        ok(all(r[1].get("cache-control") == "public, max-age=60"
               for r in results if slug(r) == "tolerance-not-met"),
           "saturate: a tolerance-not-met 422 is a cacheable domain answer (max-age=60)")
        ok(all(r[3] <= 3 * 3 + 1 for r in results), "saturate: heavy answers within 10 s")
        # a client that goes away cancels its computation
        s = socket.socket()
        s.connect(("127.0.0.1", d.port))
        s.sendall(b"GET " + (HEAVY + "98765").encode() + b" HTTP/1.1\r\nHost: x\r\n\r\n")
        time.sleep(0.3)
        s.close()
        time.sleep(0.3)
        cpu0 = cpu_seconds(d.p.pid)
        time.sleep(1.0)
        cpu1 = cpu_seconds(d.p.pid)
        ok(cpu1 - cpu0 < 0.3 * SLACK, f"saturate: {cpu1 - cpu0:.2f} s CPU in the second after the "
                              f"client left (cancelled)")
        # SIGTERM during a computation: answered within --shutdown-timeout
        out = []
        t = threading.Thread(target=lambda: out.append(get(d.port, HEAVY + "97531", timeout=20)))
        t.start()
        time.sleep(0.3)
    finally:
        t0 = time.monotonic()
        rc = d.stop()
        dt = time.monotonic() - t0
    t.join()
    ok(rc == 0, "saturate: SIGTERM -> exit 0")
    ok(out and out[0][0] in (200, 422), f"saturate: the running request was answered "
                                        f"({out[0][0] if out else None})")
    ok(dt < (3 + 1.5) * SLACK, f"saturate: exit {dt:.2f} s after SIGTERM (deadline 3 s)")


def metrics(port):
    """/metrics as {series: value}."""
    _, _, b, _ = get(port, "/metrics")
    out = {}
    for ln in b.decode().splitlines():
        if ln and not ln.startswith("#"):
            k, _, v = ln.rpartition(" ")
            out[k] = float(v)
    return out


def group_share(exe):
    """127.0.0.2 floods the compute queue with maximal-cost requests; it
    gets its own 503s (its share of the queue is full) while 127.0.0.1's
    cold requests are queued, picked first by the next free worker and
    answered 200; the gauges show the load."""
    d = Daemon(exe, "--workers", "2", "--queue", "8", "--queue-share", "2", "--deadline", "1.5",
               "--per-client", "256")
    flood, mine = [], []
    try:
        def heavy(i):
            flood.append(get(d.port, HEAVY + str(96000 + i), src="127.0.0.2", timeout=20))

        th = [threading.Thread(target=heavy, args=(i,)) for i in range(12)]
        for t in th:
            t.start()
        time.sleep(0.4)
        m = metrics(d.port)
        ok(m.get("buckled_workers_busy") == 2 and m.get("buckled_queue_depth") == 2,
           f"share: gauges while flooded: workers_busy {m.get('buckled_workers_busy')} (2), "
           f"queue_depth {m.get('buckled_queue_depth')} (2)")

        def cheap(beta):
            mine.append(get(d.port, f"/alpha?beta={beta}&tol=1e-9", timeout=20))

        tm = [threading.Thread(target=cheap, args=(b,)) for b in ("2.125", "2.375")]
        for t in tm:
            t.start()
        for t in th + tm:
            t.join()
        sts = sorted(r[0] for r in flood)
        ok(sts.count(503) == 8, f"share: 127.0.0.2's 12 requests: 2 running, 2 waiting, 8 x 503 ({sts})")
        ok(all(b"share of the compute queue" in r[2] and r[1].get("retry-after") == "1"
               for r in flood if r[0] == 503), "share: each 503 names the client's share, Retry-After")
        ok([r[0] for r in mine] == [200, 200], f"share: 127.0.0.1 served 200 ({[r[0] for r in mine]})")
        worst = max(r[3] for r in mine)
        ok(worst <= (1.5 + 1.0) * SLACK, f"share: 127.0.0.1 answered within one deadline + 1 s "
                                          f"({worst:.2f} s)")
        print(f"share: 127.0.0.2 {sts}; 127.0.0.1 answered in {worst:.2f} s")
        m = metrics(d.port)
        share = m.get('buckled_rejections_total{reason="client_share"}')
        full = m.get('buckled_rejections_total{reason="queue_full"}')
        ok(share == 8 and full == 0, f"share: rejections client_share {share} (8), queue_full {full} (0)")
        ok(m.get("buckled_workers_busy") == 0 and m.get("buckled_queue_depth") == 0,
           "share: gauges back to 0 when idle")
    finally:
        ok(d.stop() == 0, "share: SIGTERM -> exit 0")


PROFILE = "/profile?type=II&beta=2&xi_max=10&n=2001"  # 197 kB of JSON


def group_encoding(exe):
    """Issue 13, item 5: gzip negotiated by Accept-Encoding (q-values, 406),
    Vary on every cacheable answer, the compressed bytes cached, 304 with
    the 200's validators and length, 412 for a conditional POST, 415 for
    an encoded request body."""
    import gzip
    d = Daemon(exe)
    try:
        st, h, ident, _ = get(d.port, PROFILE)
        ok(st == 200 and "content-encoding" not in h and h.get("vary") == "Accept-Encoding",
           f"encoding: identity 200 with Vary ({st}, {h.get('vary')})")
        etag = h.get("etag", "")
        table = [(None, "identity"), ("gzip", "gzip"), ("gzip, deflate, br", "gzip"),
                 ("GZIP", "gzip"), ("x-gzip", "gzip"), ("br", "identity"), ("", "identity"),
                 ("*", "gzip"), ("gzip;q=0", "identity"), ("gzip;q=0.5, identity;q=1", "identity"),
                 ("gzip;q=1, identity;q=0.5", "gzip"), ("gzip;q=0.001", "identity"),
                 ("identity;q=0", 406), ("gzip;q=0, identity;q=0", 406), ("*;q=0", 406),
                 ("*;q=0, gzip", "gzip"), ("identity;q=0, gzip;q=0.1", "gzip"),
                 ("gzip;q=abc", "identity"), ("gzip;q=2", "identity"), ("gzip ; q=1.0", "gzip")]
        gz_etag = None
        for ae, want in table:
            extra = b"" if ae is None else b"Accept-Encoding: " + ae.encode() + b"\r\n"
            st, h, b, _ = get(d.port, PROFILE, extra)
            if want == 406:
                ok(st == 406 and h.get("content-type") == "application/problem+json" and
                   json.loads(b or b"{}").get("type") == "/problems/not-acceptable" and
                   h.get("access-control-allow-origin") == "*",
                   f"encoding: Accept-Encoding {ae!r}: 406 problem with CORS (got {st})")
                continue
            ce = h.get("content-encoding", "identity")
            ok(st == 200 and ce == want and h.get("vary") == "Accept-Encoding",
               f"encoding: Accept-Encoding {ae!r}: {want} (got {st} {ce}, Vary {h.get('vary')})")
            body = gzip.decompress(b) if ce == "gzip" else b
            ok(body == ident, f"encoding: Accept-Encoding {ae!r}: the same bytes once decoded")
            if ce == "gzip":
                gz_etag = gz_etag or h.get("etag")
                ok(h.get("etag") == etag[:-1] + '-gz"' and h.get("etag") == gz_etag,
                   f"encoding: the gzip form has its own strong ETag ({h.get('etag')} vs {etag})")
                ok(h.get("cache-status") == "buckled; hit", f"encoding: gzip bytes cached "
                                                            f"({h.get('cache-status')})")
        ratio = len(ident) / len(gzip.compress(ident))
        print(f"encoding: {PROFILE}: {len(ident)} bytes, gzip about {ratio:.1f}x smaller")
        # the compressed bytes count in the cache
        target = "/profile?type=II&beta=2.5&xi_max=10&n=2001"
        get(d.port, target)
        b0 = metrics(d.port)["buckled_cache_bytes"]
        st, h1, z1, _ = get(d.port, target, b"Accept-Encoding: gzip\r\n")
        b1 = metrics(d.port)["buckled_cache_bytes"]
        st, h2, z2, _ = get(d.port, target, b"Accept-Encoding: gzip\r\n")
        ok(b0 < b1 and b1 - b0 >= len(z1) and z1 == z2 and h2.get("cache-status") == "buckled; hit",
           f"encoding: gzip bytes cached next to the identity bytes (cache {b0:.0f} -> {b1:.0f} "
           f"bytes for {len(z1)} gzip bytes; second: {h2.get('cache-status')})")
        # a cold request that asks for gzip is compressed by the worker and cached
        st, h3, z3, _ = get(d.port, "/profile?type=II&beta=2.75&xi_max=10&n=2001",
                            b"Accept-Encoding: gzip\r\n")
        ok(st == 200 and h3.get("content-encoding") == "gzip" and "stored" in h3.get("cache-status", ""),
           f"encoding: a miss asking for gzip gets gzip ({st}, {h3.get('cache-status')})")
        # small bodies stay identity unless identity is refused
        st, h, b, _ = get(d.port, "/exponents?beta=0.5", b"Accept-Encoding: gzip\r\n")
        ok(st == 200 and len(b) < 256 and "content-encoding" not in h,
           f"encoding: a {len(b)}-byte body is sent as is")
        st, h, b, _ = get(d.port, "/exponents?beta=0.5", b"Accept-Encoding: gzip, identity;q=0\r\n")
        ok(st == 200 and h.get("content-encoding") == "gzip", "encoding: ... gzip when identity is refused")
        encoding_conditional(d, etag, gz_etag, len(ident))
        encoding_post(d)
    finally:
        ok(d.stop() == 0, "encoding: SIGTERM -> exit 0")


def encoding_conditional(d, etag, gz_etag, ident_len):
    """304: no content, the 200's ETag, Cache-Control, Vary and length."""
    st, h, b, _ = get(d.port, PROFILE, f"If-None-Match: {etag}\r\n".encode())
    ok(st == 304 and b == b"" and h.get("etag") == etag and
       h.get("cache-control") == "public, max-age=31536000, immutable" and
       h.get("vary") == "Accept-Encoding" and h.get("content-length") == str(ident_len),
       f"encoding: 304 keeps ETag, Cache-Control, Vary; Content-Length {h.get('content-length')} "
       f"= the 200's {ident_len}, not 0 ({st})")
    st, hz, _, _ = get(d.port, PROFILE, b"Accept-Encoding: gzip\r\n")
    st, h, b, _ = get(d.port, PROFILE, f"Accept-Encoding: gzip\r\nIf-None-Match: {gz_etag}\r\n".encode())
    ok(st == 304 and h.get("etag") == gz_etag and h.get("content-length") == hz.get("content-length"),
       f"encoding: 304 of the gzip form: its ETag and length ({st}, {h.get('content-length')})")
    st, h, b, _ = get(d.port, PROFILE, f"Accept-Encoding: gzip\r\nIf-None-Match: {etag}\r\n".encode())
    ok(st == 200 and h.get("content-encoding") == "gzip",
       f"encoding: the identity ETag does not validate the gzip form ({st})")
    st, h, b, _ = get(d.port, PROFILE, b"If-None-Match: W/" + etag.encode() + b", \"x\"\r\n")
    ok(st == 304, f"encoding: weak comparison in a list ({st})")
    st, h, _, _ = get(d.port, "/openapi.yaml", b"Accept-Encoding: gzip\r\n")
    st2, h2, b2, _ = get(d.port, "/openapi.yaml", f"Accept-Encoding: gzip\r\nIf-None-Match: {h.get('etag')}\r\n".encode())
    ok(h.get("content-encoding") == "gzip" and st2 == 304 and b2 == b"" and
       h2.get("vary") == "Accept-Encoding" and h2.get("cache-control") == "no-cache",
       f"encoding: /openapi.yaml gzip and 304 ({h.get('content-encoding')}, {st2})")
    raw_head = request("HEAD", PROFILE, ["Accept-Encoding: gzip"])
    st, h, b, _ = raw(d.port, raw_head)
    ok(st == 200 and h.get("content-encoding") == "gzip" and b == b"" and
       h.get("content-length") == hz.get("content-length"), "encoding: HEAD with gzip: headers only")


def encoding_post(d):
    """POST /scene: If-None-Match is 412 (RFC 9110 §13.1.2), encoded bodies 415."""
    body = scene()
    st, h, _, _ = raw(d.port, request("POST", "/scene", [JSON], body))
    etag = h.get("etag", "")
    ok(st == 200 and etag, "encoding: POST /scene 200 with an ETag")
    st, h, b, _ = raw(d.port, request("POST", "/scene", [JSON, "If-None-Match: " + etag], body))
    j = json.loads(b or b"{}")
    ok(st == 412 and j.get("type") == "/problems/precondition-failed" and
       h.get("access-control-allow-origin") == "*" and h.get("cache-control") == "no-store",
       f"encoding: POST /scene with a matching If-None-Match: 412 problem (got {st})")
    for inm in ["*", '"other"']:
        st, _, _, _ = raw(d.port, request("POST", "/scene", [JSON, "If-None-Match: " + inm], body))
        ok(st == 200, f"encoding: POST /scene If-None-Match {inm}: 200 (got {st})")
    for ce, want in [("gzip", 415), ("br", 415), ("deflate, gzip", 415), ("identity", 200)]:
        st, h, b, _ = raw(d.port, request("POST", "/scene", [JSON, "Content-Encoding: " + ce], body))
        ok(st == want and (want == 200 or (json.loads(b).get("type") == "/problems/unsupported-media-type"
                                          and h.get("accept-encoding") == "identity")),
           f"encoding: POST /scene Content-Encoding {ce}: {want} (got {st})")
    st, h, b, _ = raw(d.port, request("POST", "/scene", [JSON, "Accept-Encoding: gzip"], scene(n=2001, observables=["tension_profile"])))
    ok(st == 200 and h.get("content-encoding") == "gzip", "encoding: POST /scene answered with gzip")


def cpu_seconds(pid):
    with open(f"/proc/{pid}/stat") as f:
        v = f.read().rsplit(")", 1)[1].split()
    return (int(v[11]) + int(v[12])) / os.sysconf("SC_CLK_TCK")


def main():
    if len(sys.argv) != 3:
        raise SystemExit("usage: test_hostile.py GROUP BUCKLED")
    group, exe = sys.argv[1], sys.argv[2]
    {"matrix": group_matrix, "thresholds": group_thresholds, "dos": group_dos,
     "saturate": group_saturate, "share": group_share, "encoding": group_encoding}[group](exe)
    done(group)


if __name__ == "__main__":
    main()
