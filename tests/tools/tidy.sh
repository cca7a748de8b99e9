#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# tidy.sh BUILD_DIR SRC_DIR: clang-tidy (the checks of .clang-tidy, warnings
# as errors) over every .c of src/core, with the build's compile_commands.json.
set -euo pipefail
build=$1 src=$2
command -v clang-tidy >/dev/null || { echo "clang-tidy not installed (deploy/install-deps.sh)"; exit 1; }
cd "$src"

files=$( (git ls-files 'src/core/*.c' 2>/dev/null || find src/core -name '*.c') | sort)
n=$(echo "$files" | wc -l)
echo "$files" | xargs -P2 -n4 clang-tidy -p "$build" --quiet 2>/dev/null
echo "clang-tidy: $n files of src/core clean"
