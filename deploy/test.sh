#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite:
#   1. a RelWithDebInfo build with -Werror, all ctest tests;
#   2. an AddressSanitizer + UndefinedBehaviorSanitizer build (clang), all tests.
set -euo pipefail
cd "$(dirname "$0")/.."
./deploy/install-deps.sh
./deploy/build.sh build -DCMAKE_C_FLAGS=-Werror
(cd build && ctest --output-on-failure -j2)
CC=clang ./deploy/build.sh build-asan -DBK_SANITIZE=address,undefined -DBK_WITH_BENCH=OFF \
  -DCMAKE_BUILD_TYPE=Debug
(cd build-asan && ASAN_OPTIONS=detect_leaks=1 ctest --output-on-failure -j2)
