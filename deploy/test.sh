#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite:
#   1. a RelWithDebInfo build with -Werror, all ctest tests;
#   2. an AddressSanitizer + UndefinedBehaviorSanitizer build (clang), all tests.
# The daemon's tests (tests/server) also need the npm validators (Ajv,
# @redocly/cli) from tests/server/package-lock.json: installed here once with
# `npm ci` (the ctest fixture server_npm re-checks and is then a no-op).
set -euo pipefail
cd "$(dirname "$0")/.."
./deploy/install-deps.sh
./tests/server/npm_setup.sh
./deploy/build.sh build -DCMAKE_C_FLAGS=-Werror
(cd build && ctest --output-on-failure -j2)
CC=clang ./deploy/build.sh build-asan -DBK_SANITIZE=address,undefined -DBK_WITH_BENCH=OFF \
  -DCMAKE_BUILD_TYPE=Debug
(cd build-asan && ASAN_OPTIONS=detect_leaks=1 ctest --output-on-failure -j2)
