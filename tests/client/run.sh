#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# tests/client/run.sh OPENAPI_YAML BUCKLED DOCS OUTDIR: generates the types
# of openapi.yaml (openapi-typescript), type-checks client.ts against them
# with tsc --strict, then runs it against a buckled this script starts on
# 127.0.0.1 with port 0 (and stops).  --default-non-nullable=false: a
# member with a default is optional in a request (the spec's `required`
# says what a response always has).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
spec=$1 buckled=$2 docs=$3 out=$4
mkdir -p "$out"
cd "$here"
node node_modules/openapi-typescript/bin/cli.js "$spec" -o "$out/api.d.ts" --alphabetize --default-non-nullable=false
echo "client: types of $(grep -c '^    "/' "$out/api.d.ts") paths generated"
sed "s#BUILD_DIR#$out#" tsconfig.json > "$out/tsconfig.json"
cp client.ts "$out/"
cp package.json "$out/"
ln -sfn "$here/node_modules" "$out/node_modules"
(cd "$out" && node "$here/node_modules/typescript/bin/tsc" -p tsconfig.json)
echo "client: tsc --strict: no errors"
log=$out/buckled.log
# a long compute deadline: the answers are typed, whatever the machine's load
# (a loaded machine can take more than the default 2 s for POST /v1/simulate)
"$buckled" --bind 127.0.0.1 --port 0 --no-access-log --deadline 120 > "$out/port" 2> "$log" &
pid=$!
trap 'kill $pid 2>/dev/null; wait $pid 2>/dev/null || true' EXIT
for _ in $(seq 100); do grep -q listening "$out/port" 2>/dev/null && break; sleep 0.1; done
port=$(sed -n 's/.*listening on 127\.0\.0\.1:\([0-9]*\)$/\1/p' "$out/port")
[ -n "$port" ] || { echo "client: buckled did not start: $(cat "$log")" >&2; exit 1; }
node "$out/client.js" "http://127.0.0.1:$port" "$docs"
