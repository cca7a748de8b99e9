#!/usr/bin/env bash
# Installs the validators of package-lock.json into node_modules/ here with
# `npm ci`, unless the installed tree was made from this very lock file.
set -euo pipefail
cd "$(dirname "$0")"
npm=${1:-npm}
stamp=node_modules/.buckle-lock-sha256
want=$(sha256sum package-lock.json | cut -d' ' -f1)
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ] && [ -f node_modules/ajv/package.json ] &&
   [ -f node_modules/@redocly/cli/bin/cli.js ] && [ -f node_modules/yaml/package.json ]; then
  echo "npm_setup: node_modules current"
  exit 0
fi
"$npm" ci --no-audit --no-fund --loglevel=error
echo "$want" > "$stamp"
echo "npm_setup: installed $(node -e 'const l=require("./package-lock.json");console.log(Object.keys(l.packages).length-1)') packages"
