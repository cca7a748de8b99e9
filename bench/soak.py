#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""soak.py BUCKLED [SECONDS] -- the soak benchmark of issue 11 (not a test).

One buckled on 127.0.0.1 (--port 0, --cache-mb 64), for SECONDS (60):
  cheap      /healthz and a cached /alpha, back to back (latency sampled)
  cold       /alpha and /exponents with fresh beta values (cache misses)
  expensive  /bulk with 100000 taus (cut at the deadline: 422) and POST
             /scene with a 2000-point table spectrum and 200 times
  hostile    a rotation of refused requests (NaN, %00, 461 arguments,
             conflicting Content-Length, text/plain POST, 9 KiB header,
             a bad second request on a kept-alive connection, a bad chunk
             size, a chunk without its CRLF: the gate's relay, §2a)
  slow       16 sockets from 127.0.0.2 trickling a header byte a second
RSS of the daemon is sampled every second.  Printed: requests and statuses
per class, 5xx other than 503, p50/p99 of the cheap requests, RSS baseline,
peak and end (after 5 s of quiet) against --cache-mb plus MARGIN_MB, and the
load average before and after.  Loopback only; every loop is bounded by
the duration."""
import json, os, random, re, socket, subprocess, sys, threading, time

exe = sys.argv[1]
secs = float(sys.argv[2]) if len(sys.argv) > 2 else 60.0
p = subprocess.Popen([exe, "--port", "0", "--no-access-log", "--cache-mb", "64"],
                     stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
port = int(re.search(r":(\d+)$", p.stdout.readline().strip()).group(1))


def rss_mb():
    with open(f"/proc/{p.pid}/status") as f:
        for ln in f:
            if ln.startswith("VmRSS:"):
                return int(ln.split()[1]) / 1024.0
    return 0.0


def send(data, timeout=10.0, src="127.0.0.1"):
    t0 = time.monotonic()
    s = socket.socket()
    s.settimeout(timeout)
    s.bind((src, 0))
    try:
        s.connect(("127.0.0.1", port))
        s.sendall(data)
        out = b""
        while True:
            d = s.recv(1 << 20)
            if not d:
                break
            out += d
    except OSError:
        out = b""
    s.close()
    sts = [int(x) for x in re.findall(rb"(?:^|\n)HTTP/1\.1 (\d{3})", out)]
    return (sts[-1] if sts else 0), time.monotonic() - t0


def get(t):
    return send(b"GET /v1" + t.encode() + b" HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n")


def post(body, ct="application/json"):
    return send(b"POST /v1/scene HTTP/1.1\r\nHost: x\r\nConnection: close\r\nContent-Type: " +
                ct.encode() + b"\r\nContent-Length: %d\r\n\r\n" % len(body) + body)


stats = {}
lock = threading.Lock()
lat = []
end = time.monotonic() + secs


def note(cls, st):
    with lock:
        stats.setdefault(cls, {}).setdefault(st, 0)
        stats[cls][st] += 1


def cheap():
    while time.monotonic() < end:
        for t in ("/healthz", "/alpha?beta=2"):
            st, dt = get(t) if t != "/healthz" else send(
                b"GET /healthz HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n")
            note("cheap", st)
            with lock:
                lat.append(dt)


def cold():
    r = random.Random(1)
    while time.monotonic() < end:
        b = 1.0 + 2.0 * r.random()
        st, _ = get(f"/alpha?beta={b:.15f}")
        note("cold", st)
        st, _ = get(f"/exponents?beta={b:.15f}")
        note("cold", st)


table = {"rod": {"L": 1e-5, "lp": 1e-5}, "solvent": {"eta": 1e-3, "T": 300},
         "initial": {"spectrum": "table", "q": [1e5 * 1.004 ** i for i in range(2000)],
                     "eps": [1e-9 * 1.004 ** (-2 * i) for i in range(2000)]},
         "times": [1e-4 * 1.02 ** i for i in range(200)], "observables": ["tension_mid"]}


def expensive():
    i = 0
    while time.monotonic() < end:
        i += 1
        st, _ = get(f"/bulk?spectrum=power&beta=0.5&n_max=1e300&tau_min=1e-10&tau_max=1&n={90000 + i}")
        note("expensive", st)
        table["tol"] = 1e-6 * (1 + i % 50)
        st, _ = post(json.dumps(table).encode())
        note("expensive", st)


hostile_reqs = [
    b"GET /v1/alpha?beta=NaN HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n",
    b"GET /v1/alpha?beta=2%00x HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n",
    b"GET /v1/alpha?" + b"beta=2&" * 461 + b" HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n",
    b"POST /v1/scene HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: 0\r\nContent-Length: 44\r\n\r\n",
    b"POST /v1/scene HTTP/1.1\r\nHost: x\r\nConnection: close\r\nContent-Type: text/plain\r\nContent-Length: 2\r\n\r\n{}",
    b"GET /healthz HTTP/1.1\r\nHost: x\r\nX-A: " + b"a" * 9000 + b"\r\n\r\n",
    # a clean first request, then a bad one on the same connection (the status noted is the last)
    b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\nGET /healthz HTTP/1.1\r\nHost: x\r\nContent-Length: -1\r\n\r\n",
    b"POST /v1/scene HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\nzz\r\n{}\r\n0\r\n\r\n",
    b"POST /v1/scene HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\n2\r\n{}0\r\n\r\n",
]


def hostile():
    i = 0
    while time.monotonic() < end:
        st, _ = send(hostile_reqs[i % len(hostile_reqs)])
        note("hostile", st)
        i += 1


def slow():
    socks = []
    while time.monotonic() < end:
        while len(socks) < 16:
            s = socket.socket()
            s.bind(("127.0.0.2", 0))
            try:
                s.connect(("127.0.0.1", port))
                s.send(b"GET /healthz HTTP/1.1\r\n")
                socks.append(s)
            except OSError:
                s.close()
                break
        for s in list(socks):
            try:
                s.send(b"X")
            except OSError:
                socks.remove(s)
                s.close()
                note("slow", "cut")
        time.sleep(1.0)
    for s in socks:
        s.close()


MARGIN_MB = 48  # allocator arenas of 2 workers and 2 I/O threads, the 15 MB bodies in flight
load0 = open("/proc/loadavg").read().split()[:3]
base = rss_mb()
rss = []
th = [threading.Thread(target=f) for f in (cheap, cheap, cold, expensive, hostile, slow)]
for t in th:
    t.start()
while time.monotonic() < end:
    rss.append(rss_mb())
    time.sleep(1.0)
for t in th:
    t.join()
time.sleep(5.0)
rss_end = rss_mb()
s = socket.create_connection(("127.0.0.1", port))
s.sendall(b"GET /metrics HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n")
mtext = b""
while True:
    d = s.recv(1 << 16)
    if not d:
        break
    mtext += d
s.close()
m = re.search(rb"\nbuckled_cache_bytes (\d+)", mtext)
cache_mb = int(m.group(1)) / 1048576 if m else float("nan")
m = re.search(rb"\nbuckled_cache_entries (\d+)", mtext)
cache_n = int(m.group(1)) if m else -1
p.terminate()
p.wait(30)
lat.sort()
bad5xx = sum(n for c in stats.values() for st, n in c.items() if isinstance(st, int) and st >= 500 and st != 503)
print(f"soak: {secs:.0f} s, buckled --cache-mb 64; load average {' '.join(load0)} before, "
      f"{' '.join(open('/proc/loadavg').read().split()[:3])} after")
for c in ("cheap", "cold", "expensive", "hostile", "slow"):
    print(f"  {c:9s} " + ", ".join(f"{k}: {v}" for k, v in sorted(stats.get(c, {}).items(), key=str)))
print(f"  5xx other than 503: {bad5xx}")
print(f"  cheap latency: p50 {lat[len(lat) // 2] * 1e3:.1f} ms, p99 {lat[int(0.99 * (len(lat) - 1))] * 1e3:.1f} ms ({len(lat)} requests)")
print(f"  RSS: baseline {base:.1f} MB, peak {max(rss):.1f} MB, end (5 s quiet) {rss_end:.1f} MB; samples {len(rss)}")
print(f"  the cache at the end: {cache_n} entries, {cache_mb:.1f} MB; RSS end - baseline - cache: {rss_end - base - cache_mb:.1f} MB")
print(f"  RSS every second under baseline + --cache-mb 64 + margin {MARGIN_MB} MB = {base + 64 + MARGIN_MB:.1f} MB: "
      f"{'yes' if max(rss) <= base + 64 + MARGIN_MB else 'NO'}; samples over 64 MB + baseline: "
      f"{sum(1 for r in rss if r > base + 64)}")
