#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The systemd unit (issue 15): deploy/systemd/buckled.service, with its
# ExecStart and EnvironmentFile pointed at this build and this repository,
#  1. passes `systemd-analyze verify` with no message at all;
#  2. has a `systemd-analyze security` exposure of at most $BK_MAX_EXPOSURE
#     (printed: the score quoted in the README);
#  3. ties MemoryMax to the cache: MemoryMax >= BUCKLED_CACHE_MB +
#     MAX_CONNECTIONS x CONN_MEMORY_KB + 64 MiB (deploy/systemd/buckled.default),
#     and TimeoutStopSec > BUCKLED_SHUTDOWN_TIMEOUT;
#  4. allows every system call the daemon makes (strace over a request mix,
#     checked against the unit's SystemCallFilter by syscalls.py): systemd
#     itself cannot run here, so this is how the filter is known not to kill it.
#   systemd.sh SOURCE_DIR BUCKLED
set -euo pipefail
src=$1 buckled=$2
max_exposure=${BK_MAX_EXPOSURE:-2.0}
tmp=$(mktemp -d /tmp/buckle-systemd.XXXXXX)
pid=
cleanup() { [ -z "$pid" ] || kill -KILL "$pid" 2>/dev/null || true; rm -rf "$tmp"; }
trap cleanup EXIT
fail() { echo "systemd: FAIL: $*" >&2; exit 1; }
unit=$tmp/buckled.service
defaults=$src/deploy/systemd/buckled.default
sed -e "s|^ExecStart=/usr/bin/buckled|ExecStart=$buckled|" \
    -e "s|^EnvironmentFile=/etc/default/buckled|EnvironmentFile=$defaults|" \
    "$src/deploy/systemd/buckled.service" > "$unit"
grep -q "^ExecStart=$buckled\$" "$unit" || fail "ExecStart=/usr/bin/buckled not found in the unit"

# 1. verify: clean means no output.
out=$(systemd-analyze verify "$unit" 2>&1) || fail "systemd-analyze verify: $out"
[ -z "$out" ] || fail "systemd-analyze verify printed: $out"
echo "systemd: systemd-analyze verify: clean"

# 2. security score.
sec=$(systemd-analyze security --offline=yes "$unit" 2>&1 || true)
score=$(sed -n 's/.*Overall exposure level for [^:]*: \([0-9.]*\).*/\1/p' <<<"$sec")
[ -n "$score" ] || fail "no exposure level in: $sec"
echo "systemd: systemd-analyze security: exposure $score (at most $max_exposure)"
awk -v s="$score" -v m="$max_exposure" 'BEGIN { exit !(s <= m) }' || fail "exposure $score > $max_exposure"

# 3. MemoryMax and TimeoutStopSec against the environment file.
val() { sed -n "s/^$1=//p" "$2" | tail -1; }
mem=$(val MemoryMax "$unit"); stop=$(val TimeoutStopSec "$unit")
[[ $mem =~ ^([0-9]+)M$ ]] || fail "MemoryMax=$mem is not in MiB"
need=$(( $(val BUCKLED_CACHE_MB "$defaults") \
       + $(val BUCKLED_MAX_CONNECTIONS "$defaults") * $(val BUCKLED_CONN_MEMORY_KB "$defaults") / 1024 + 64 ))
(( ${BASH_REMATCH[1]} >= need )) || fail "MemoryMax=$mem below cache + connections + 64 MiB = ${need}M"
(( stop > $(val BUCKLED_SHUTDOWN_TIMEOUT "$defaults") )) || fail "TimeoutStopSec=$stop <= BUCKLED_SHUTDOWN_TIMEOUT"
echo "systemd: MemoryMax=$mem >= ${need}M; TimeoutStopSec=$stop > BUCKLED_SHUTDOWN_TIMEOUT"

# 4. the daemon's system calls under the unit's filter.
strace -f -qq -o "$tmp/strace.log" "$buckled" --port 0 --no-access-log > "$tmp/out" 2>"$tmp/err" &
spid=$!
for _ in $(seq 100); do grep -q listening "$tmp/out" 2>/dev/null && break; sleep 0.1; done
port=$(sed -n 's/.*listening on .*:\([0-9]*\)$/\1/p' "$tmp/out")
[ -n "$port" ] || fail "buckled did not start under strace: $(cat "$tmp/err")"
pid=$(pgrep -P "$spid" -x buckled || true)
[ -n "$pid" ] || pid=$(pgrep -P "$spid" | head -1)
base=http://127.0.0.1:$port
for t in 'alpha?beta=2' 'alpha?beta=2' 'profile?type=II&beta=2&xi=0.5,1,2' \
         'tension?spectrum=thermal&lp=1&L=10&tau=1&n=5' 'bulk?spectrum=flat&n_max=1e20&n=5' \
         'alpha?beta=7' healthz metrics openapi.yaml ''; do
  case $t in alpha*|profile*|tension*|bulk*) t=v1/$t ;; esac
  curl -s -o /dev/null --max-time 30 "$base/$t" || fail "curl $t"
done
curl -s -o /dev/null --max-time 30 -H 'Content-Type: application/json' \
     --data-binary @"$src/docs/scene-actin.json" "$base/v1/scene" || fail "curl POST /v1/scene"
kill -TERM "$pid"
wait "$spid" || true
pid=
/usr/bin/python3 "$src/tests/deploy/syscalls.py" "$unit" "$tmp/strace.log"
echo "systemd: all checks passed"
