#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs what is missing, builds, and runs the whole test suite:
#   1. a RelWithDebInfo build with -Werror, all ctest tests;
#   2. an AddressSanitizer + UndefinedBehaviorSanitizer build (clang), all tests;
#   3. a ThreadSanitizer build (clang): the threaded core tests and the daemon's
#      concurrency tests (issue 11);
#   4. valgrind memcheck over the core tests and the CLI (tests/memcheck.sh);
#   5. libFuzzer (clang): each target replays its corpus, then fuzzes 20 s.
# Latency bounds of the hostile tests are scaled by BK_LATENCY_SLACK under
# the sanitizers.
# The daemon's tests (tests/server) also need the npm validators (Ajv,
# @redocly/cli) from tests/server/package-lock.json: installed here once with
# `npm ci` (the ctest fixture server_npm re-checks and is then a no-op).
set -euo pipefail
cd "$(dirname "$0")/.."
./deploy/install-deps.sh
./tests/server/npm_setup.sh
./deploy/build.sh build -DCMAKE_C_FLAGS=-Werror
# the latency-bound hostile tests run after the rest, alone, so that a
# parallel CPU-heavy test (test_sim) does not count against their deadlines
(cd build && ctest --output-on-failure -j2 -E '^server_hostile_')
(cd build && ctest --output-on-failure -j1 -R '^server_hostile_')
CC=clang ./deploy/build.sh build-asan -DBK_SANITIZE=address,undefined -DBK_WITH_BENCH=OFF \
  -DCMAKE_BUILD_TYPE=Debug
(cd build-asan && ASAN_OPTIONS=detect_leaks=1 ctest --output-on-failure -j2 -E '^server_hostile_')
(cd build-asan && BK_LATENCY_SLACK=4 ASAN_OPTIONS=detect_leaks=1 ctest --output-on-failure -j2 \
  -R '^server_hostile_')
CC=clang ./deploy/build.sh build-tsan -DBK_SANITIZE=thread -DBK_WITH_BENCH=OFF
(cd build-tsan && TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" BK_LATENCY_SLACK=4 \
  ctest --output-on-failure -j2 \
  -R '^(test_threads|test_hardening|server_(concurrency|cache|eviction|shutdown|hostile_saturate))$')
./tests/memcheck.sh build
CC=clang ./deploy/build.sh build-fuzz -DBK_SANITIZE=fuzzer-no-link,address,undefined \
  -DBK_WITH_FUZZ=ON -DBK_WITH_SERVER=OFF -DBK_WITH_BENCH=OFF
(cd build-fuzz && ctest --output-on-failure -j2 -L fuzz)
