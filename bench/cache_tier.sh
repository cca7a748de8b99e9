#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Throughput of the cache tier (not a test): wrk against one buckled
# replica, then against nginx (deploy/nginx/buckle.conf) in front of two
# replicas, for two request mixes:
#   cached    12 targets cycled (after one warm-up pass: cache hits; the
#             single replica answers from its own cache, the tier from nginx's)
#   uncached  every request new (alpha, profile, tension with a counter in the
#             parameters): each one is computed by a replica
#   bench/cache_tier.sh [BUILD_DIR]   (env: DURATION=5 CONNS=32 THREADS=2)
# Prints requests/s and the ratio tier / single per mix, then the cost of
# the normalised cache key on hits: the cached mix through a second nginx
# whose key is the request as sent (no auth_request subrequest), against
# the tier's.  All on loopback, on this machine's cores (the tier's
# replicas and nginx share them).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
daemon=$build/src/server/buckled
NGINX=$(command -v nginx || echo /usr/sbin/nginx)
DURATION=${DURATION:-5}; CONNS=${CONNS:-32}; WRK_THREADS=${THREADS:-2}
cores=$(nproc)
tmp=$(mktemp -d /tmp/cache_tier.XXXXXX)
chmod 755 "$tmp"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null && wait "$p" 2>/dev/null || true; done
  rm -rf "$tmp"
}
trap cleanup EXIT

replica() { # NAME -> starts it, its pid in $tmp/NAME.pid (run in the parent shell)
  "$daemon" --bind 127.0.0.1 --port 0 --no-access-log >"$tmp/$1.out" 2>"$tmp/$1.err" &
  pids+=($!)
}
port_of() { # NAME -> its port, once it listens
  for _ in $(seq 100); do grep -q listening "$tmp/$1.out" && break; sleep 0.05; done
  sed -n 's/^buckled listening on .*:\([0-9]*\)$/\1/p' "$tmp/$1.out"
}

cat >"$tmp/cached.lua" <<'LUA'
local t = {"/v1/alpha?beta=2", "/v1/alpha?beta=1.5", "/v1/exponents?beta=0.5",
  "/v1/profile?type=II&beta=2&xi=0.5,1,2", "/v1/profile?type=I&beta=0&alpha_inf=1&xi_max=5&n=11&format=csv",
  "/v1/bulk?spectrum=flat&n_max=1e20&tau_min=1e-12&tau_max=1e3&n=50", "/v1/tension?spectrum=thermal&lp=1&L=10&tau=1&n=5",
  "/v1/amplification?alpha=2&n=5", "/v1/alpha/curve?beta_min=1.1&beta_max=2.9&n=5", "/v1/alpha?beta=2.5",
  "/v1/profile?type=II&beta=2.5&xi_max=8&n=50", "/v1/alpha?beta=3.5"}
local i = 0
request = function() i = i + 1; return wrk.format("GET", t[i % #t + 1]) end
LUA
cat >"$tmp/uncached.lua" <<'LUA'
local id, i = 0, 0
setup = function(thread) thread:set("id", math.random(1, 1000000000)) end
init = function() id = tonumber(wrk.thread:get("id")) or 0 end
request = function()
  i = i + 1
  local x = (id * 7919 + i) % 900000
  local k = i % 3
  if k == 0 then return wrk.format("GET", string.format("/v1/alpha?beta=%.7f", 1.01 + x * 1e-6)) end
  if k == 1 then return wrk.format("GET", string.format("/v1/profile?type=II&beta=%.7f&xi_max=8&n=50", 1.05 + x * 1e-6)) end
  return wrk.format("GET", string.format("/v1/tension?spectrum=thermal&lp=1&L=%.6f&tau=0.1&n=21", 5 + x * 1e-5))
end
LUA

warm() { # BASE: one pass over the cached targets
  for q in "/v1/alpha?beta=2" "/v1/alpha?beta=1.5" "/v1/exponents?beta=0.5" "/v1/profile?type=II&beta=2&xi=0.5,1,2" \
           "/v1/profile?type=I&beta=0&alpha_inf=1&xi_max=5&n=11&format=csv" \
           "/v1/bulk?spectrum=flat&n_max=1e20&tau_min=1e-12&tau_max=1e3&n=50" \
           "/v1/tension?spectrum=thermal&lp=1&L=10&tau=1&n=5" "/v1/amplification?alpha=2&n=5" \
           "/v1/alpha/curve?beta_min=1.1&beta_max=2.9&n=5" "/v1/alpha?beta=2.5" \
           "/v1/profile?type=II&beta=2.5&xi_max=8&n=50" "/v1/alpha?beta=3.5"; do
    curl -s -o /dev/null "$1$q"
  done
}
rps() { # BASE SCRIPT
  wrk -t"$WRK_THREADS" -c"$CONNS" -d"${DURATION}s" -s "$2" "$1" >"$tmp/wrk.txt" 2>&1
  local bad
  bad=$(awk '/Non-2xx or 3xx responses:/{n=$NF} /Socket errors:/{n=n"+sock"} END{print n+0}' "$tmp/wrk.txt")
  [ "$bad" = 0 ] || grep -q "alpha?beta=3.5" "$2" || echo "cache_tier: WARNING: $bad failed responses ($2)" >&2
  awk '/^Requests\/sec:/{print $2}' "$tmp/wrk.txt"
}

replica single; replica a; replica b   # not in $(...): the pids must reach cleanup
single=$(port_of single); a=$(port_of a); b=$(port_of b)
nport=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
conf=$(python3 -c "import sys; sys.path.insert(0, 'tests/deploy'); import fault; print(fault.nginx_conf('.', '$tmp', $nport, ($a, $b), $cores))")
"$NGINX" -p "$tmp" -e "$tmp/error.log" -c "$conf" -g 'daemon off;' 2>"$tmp/nginx.err" &
pids+=($!)
for _ in $(seq 100); do curl -s -o /dev/null "http://127.0.0.1:$nport/nginx-health" && break; sleep 0.05; done

# the same tier keyed on the request as sent: the key subrequest left out
rport=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
mkdir -p "$tmp/raw"; chmod 755 "$tmp/raw"
rconf=$(python3 -c "import sys; sys.path.insert(0, 'tests/deploy'); import fault; print(fault.nginx_conf('.', '$tmp/raw', $rport, ($a, $b), $cores))")
python3 - "$rconf" <<'PY'
import re, sys
p = sys.argv[1]
s = open(p).read()
s, n = re.subn(r"\n\s*(auth_request|auth_request_set|proxy_cache_bypass|proxy_no_cache|error_page) [^\n]*;", "", s)
s, k = re.subn(r"\nmap \$buckle_key \$buckle_nokey \{[^}]*\}", "", s)
s, m = re.subn(r'proxy_cache_key "\$request_method \$buckle_key";', 'proxy_cache_key "$request_method $request_uri";', s)
if (n, k, m) != (5, 1, 1):
    sys.exit("cache_tier: buckle.conf has changed: %d, %d, %d rewritten" % (n, k, m))
open(p, "w").write(s)
PY
"$NGINX" -p "$tmp/raw" -e "$tmp/raw/error.log" -c "$rconf" -g 'daemon off;' 2>"$tmp/raw/nginx.err" &
pids+=($!)
for _ in $(seq 100); do curl -s -o /dev/null "http://127.0.0.1:$rport/nginx-health" && break; sleep 0.05; done

s_base=http://127.0.0.1:$single t_base=http://127.0.0.1:$nport r_base=http://127.0.0.1:$rport
warm "$s_base"; warm "$t_base"; warm "$t_base"; warm "$r_base"; warm "$r_base"
hit=$(curl -s -o /dev/null -D - "$t_base/v1/alpha?beta=2" | tr -d '\r' | sed -n 's/^X-Cache-Status: //p')
echo "cache_tier: $cores cores; wrk -t$WRK_THREADS -c$CONNS -d${DURATION}s; nginx $cores workers, replicas with $cores threads each; warm tier answer: $hit"
printf '%-10s %16s %16s %8s\n' mix "single req/s" "nginx+2 req/s" ratio
for mix in cached uncached; do
  s=$(rps "$s_base" "$tmp/$mix.lua")
  t=$(rps "$t_base" "$tmp/$mix.lua")
  printf '%-10s %16s %16s %8s\n' "$mix" "$s" "$t" "$(python3 -c "print(f'{$t/$s:.2f}')")"
done
r=$(rps "$r_base" "$tmp/cached.lua")
t=$(rps "$t_base" "$tmp/cached.lua")
echo "cache_tier: cost of the normalised key on hits (cached mix, tier): key as sent $r req/s," \
     "normalised key $t req/s, ratio $(python3 -c "print(f'{$t/$r:.2f}')")"
