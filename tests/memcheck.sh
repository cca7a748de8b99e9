#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# memcheck.sh BUILD_DIR — valgrind memcheck over the core tests and the CLI
# (issue 11): every run must end with zero errors and zero leaked blocks
# (definite, indirect and possible; "still reachable" is GSL's and
# jansson's one-time state).  test_accuracy and test_threads are left out
# (20 s native, about 15 min under valgrind; test_threads runs under
# ThreadSanitizer instead).  Two runs at a time.
set -euo pipefail
b=$(cd "$1" && pwd)
src=$(cd "$(dirname "$0")/.." && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cli=$b/src/cli/buckle
{
  for t in test_similarity test_boundary test_api test_adiabatic test_units test_physics \
           test_umbrella test_confined test_scene test_regimes test_hardening; do
    [ -x "$b/tests/core/$t" ] && echo "$b/tests/core/$t"
  done
  # the CLI: results, CSV, problems, scene files, stdin, an unreadable and an endless input
  echo "$cli alpha beta=2"
  echo "$cli profile type=II beta=2 xi=0.5,1,2 format=csv"
  echo "$cli bulk spectrum=peaked n_max=1e20 n0=1e16 w=1e16 tau=1e-12,1"
  echo "$cli modes spectrum=power beta=2 n_max=1e6 tau=1e-4 max_rows=20"
  echo "$cli tension spectrum=thermal lp=1 L=10 tau=1 n=5"
  echo "$cli scene $src/docs/scene-actin.json"
  echo "$cli scene - <$src/docs/scene-microtubule.json"
  echo "$cli simulate $src/docs/simulate-hinged.json"
  echo "$cli scene $src/tests/fuzz/corpus/scene/verify"
  echo "$cli alpha beta=NaN"
  echo "$cli scene /nonexistent"
  echo "$cli scene /dev/zero"
  echo "$cli nope"
} > "$out/runs"
cat > "$out/one.sh" <<'EOS'
#!/usr/bin/env bash
# one run: exit 99 is valgrind's (an error or a leak); the program's own
# status (2, 3 for the problems asked for) is fine
log=$(mktemp "$OUT/log.XXXXXX")
cd "$(dirname "${1%% *}")"
eval "valgrind -q --error-exitcode=99 --leak-check=full \
  --show-leak-kinds=definite,indirect,possible \
  --errors-for-leak-kinds=definite,indirect,possible $1" >/dev/null 2>"$log"
rc=$?
if [ $rc = 99 ] || grep -q "^==[0-9]*==" "$log"; then
  echo "memcheck: FAIL ($rc): $1"; cat "$log"; exit 1
fi
echo "memcheck: clean: $1"
EOS
chmod +x "$out/one.sh"
OUT=$out xargs -P2 -d '\n' -n1 "$out/one.sh" < "$out/runs"
echo "memcheck: $(wc -l < "$out/runs") runs, zero errors, zero leaks"
