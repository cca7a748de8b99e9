#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Regenerates docs/simulation.png and bench/results/simulate.md (the
# benchmark's tables):  bench/simulate.sh [--no-peer]
# Builds first (build/); needs gnuplot (deploy/install-deps.sh installs it)
# and Debian's python3-scipy for the peer.  About 6 minutes of CPU, 75 s of
# them the peer's one run at M = 1024 (more wall time on a loaded machine:
# the tables quote CPU time).
set -euo pipefail
cd "$(dirname "$0")/.."
./deploy/build.sh build >/dev/null
mkdir -p bench/results docs
build/bench/bench_simulate --dump bench/results
gnuplot bench/simulate.gp
build/bench/bench_simulate "$@" | tee bench/results/simulate.md
