#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs what buckle needs on Debian 12 (as root), skipping what is there.
# Build: cmake, a C compiler, GSL, jansson, libmicrohttpd, zlib; tests: clang
# (sanitizers), curl/libcurl, Python's mpmath/scipy (references, baseline),
# Node.js/npm (OpenAPI and JSON-schema validators; the dashboard's uPlot),
# chromium (the dashboard's browser test, driven by playwright-core from npm);
# benchmarks: wrk, nginx; deployment checks: systemd-analyze, strace, nginx,
# debootstrap (fresh Debian); valgrind (memcheck stage of deploy/test.sh).
set -euo pipefail
pkgs=(build-essential cmake pkg-config git ca-certificates
      libgsl-dev libjansson-dev libmicrohttpd-dev zlib1g-dev
      clang clang-format clang-tidy libclang-rt-14-dev curl libcurl4-openssl-dev
      python3 python3-mpmath python3-numpy python3-scipy python3-jsonschema python3-yaml
      nodejs npm chromium fonts-dejavu-core wrk nginx-light gnuplot-nox procps
      systemd strace debootstrap valgrind)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# a newer Node.js from elsewhere counts as installed
if command -v node >/dev/null && command -v npm >/dev/null; then
  tmp=(); for p in "${missing[@]}"; do [[ $p == nodejs || $p == npm ]] || tmp+=("$p"); done
  missing=("${tmp[@]+"${tmp[@]}"}")
fi
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" != 0 ]; then
    echo "install-deps: missing ${missing[*]}; run as root" >&2; exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
