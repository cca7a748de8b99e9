#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The Debian packages on a brand-new Debian 12 (issue 15): builds the .debs
# (deploy/package.sh), then in ../shared/tools/fresh-debian (a debootstrap
# chroot; needs root, takes minutes) installs them with apt-get, which must
# pull in every dependency, and checks from the installed paths:
#   - buckle (/usr/bin) prints alpha_2; buckled starts with the packaged
#     /etc/default/buckled (port 0), answers /healthz, GET /alpha?beta=2
#     byte-identical to the CLI, /openapi.yaml from /usr/share/buckle;
#     SIGTERM ends it with status 0;
#   - with gcc and pkg-config added, a program built against libbuckle-dev by
#     `pkg-config --cflags --libs buckle` prints the CLI's alpha_2;
#   - before that, the Dockerfile's runtime packages are these .debs'
#     Depends (tests/deploy/manifests.mjs, given dpkg-deb's fields).
# The ctest deploy_debian (label deploy) runs it with BUILD_DIR under the
# build tree; it is skipped (exit 77) where it cannot run: not root, no
# fresh-debian (FRESH_DEBIAN, else ../shared/tools/fresh-debian beside the
# repository), or already inside a chroot (fresh-debian's own, running the
# suite: a chroot there cannot nest).  The Dockerfile cross-check needs the
# npm modules of tests/deploy; without them (outside CI) it is left out.
#   tests/deploy/debian.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
dir=${1:-build-deb}
fresh=${FRESH_DEBIAN:-../shared/tools/fresh-debian}
skip() { echo "debian: skipped: $*"; exit 77; }
[ "$(id -u)" = 0 ] || skip "needs root (debootstrap, chroot)"
[ -f "$fresh" ] || skip "no $fresh (set FRESH_DEBIAN to the fresh-debian script)"
# ischroot (debianutils) says 0 inside a chroot; there, too, no mount has
# its mount point at / (the machine's root mount lies outside)
if ischroot 2>/dev/null || ! awk '$5 == "/" {f = 1} END {exit !f}' /proc/self/mountinfo; then
  skip "inside a chroot (fresh-debian cannot nest one)"
fi
./deploy/package.sh "$dir" >/dev/null
# the Dockerfile's runtime packages against these very .debs' Depends
deps=$(for d in "$dir"/buckled_*.deb "$dir"/libbuckle[0-9]*.deb; do dpkg-deb -f "$d" Depends; done | paste -sd, -)
rc=0
./deploy/npm-ci.sh tests/deploy >/dev/null || rc=$?   # 77: no npm here (an error under CI)
case $rc in
  0) (cd tests/deploy && node manifests.mjs "$PWD/../.." "$deps") ;;
  77) echo "debian: no npm modules in tests/deploy: Dockerfile cross-check left out" ;;
  *) exit "$rc" ;;
esac
stage=$(mktemp -d /tmp/buckle-debs.XXXXXX)
trap 'rm -rf "$stage"' EXIT
cp "$dir"/*.deb tests/install/consumer/consumer.c "$stage/"
for d in "$stage"/*.deb; do dpkg-deb -f "$d" Package; done > "$stage/packages"
dpkg-deb -f "$dir"/buckled_*.deb Version > "$stage/version"
echo "debian: packages $(tr '\n' ' ' < "$stage/packages")version $(cat "$stage/version")"
cat > "$stage/inside.sh" <<'IN'
set -euo pipefail
fail() { echo "debian: FAIL: $*" >&2; exit 1; }
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends /srv/project/shared/*.deb >/dev/null
ver=$(cat /srv/project/shared/version)
# shellcheck disable=SC2046
dpkg-query -W -f='${Package} ${Version} ${Status}\n' $(cat /srv/project/shared/packages)
cli=$(/usr/bin/buckle alpha beta=2)
echo "debian: buckle alpha beta=2 -> $cli"
set -a; . /etc/default/buckled; set +a
BUCKLED_PORT=0 /usr/bin/buckled --no-access-log > /tmp/out 2>/tmp/err &
pid=$!
for _ in $(seq 100); do grep -q listening /tmp/out && break; sleep 0.1; done
port=$(sed -n 's/.*:\([0-9]*\)$/\1/p' /tmp/out)
[ -n "$port" ] || fail "buckled did not start: $(cat /tmp/err)"
get() { # PATH -> body (HTTP/1.0 over bash's /dev/tcp: minbase has no curl)
  exec 3<>/dev/tcp/127.0.0.1/"$port"
  printf 'GET %s HTTP/1.0\r\nHost: 127.0.0.1\r\n\r\n' "$1" >&3
  sed '1,/^\r$/d' <&3; exec 3<&-
}
[ "$(get /healthz)" = '{"status":"ok","version":"'"$ver"'","meta":{"software":"buckle","version":"'"$ver"'","api":"v1","request":"GET /healthz"}}' ] || fail "/healthz: $(get /healthz)"
[ "$(get '/v1/alpha?beta=2')" = "$cli" ] || fail "/alpha body differs from the CLI's"
get /openapi.yaml | cmp -s - /usr/share/buckle/openapi.yaml || fail "/openapi.yaml is not /usr/share/buckle/openapi.yaml"
echo "debian: buckled on port $port: /healthz, /alpha == CLI, /openapi.yaml from /usr/share/buckle"
kill -TERM "$pid"; wait "$pid" || fail "buckled exited $? on SIGTERM"
apt-get install -y -qq --no-install-recommends gcc libc6-dev pkg-config >/dev/null
# shellcheck disable=SC2046
gcc -o /tmp/consumer /srv/project/shared/consumer.c $(pkg-config --cflags --libs buckle)
out=$(/tmp/consumer)
want=$(sed 's/.*"alpha":\([^,]*\),.*/\1/' <<<"$cli")
# the same double (the CLI prints the shortest round-trip form, %.17g here)
awk -v o="$out" -v v="$ver" -v w="$want" 'BEGIN { split(o, f, " "); exit !(f[1] == v && f[2] + 0 == w + 0) }' ||
  fail "consumer printed '$out', CLI's alpha is $want"
echo "debian: pkg-config consumer against libbuckle-dev: $out"
echo "debian: all checks passed"
IN
FRESH_SHARED=$stage bash "$fresh" . 'bash /srv/project/shared/inside.sh'
