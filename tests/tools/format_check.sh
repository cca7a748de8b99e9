#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# format_check.sh SRC_DIR: every .c and .h under src, include, tests and bench
# is as .clang-format lays it out (issue 12: the tree was formatted once, on
# b133aba, and stays so).  Prints the files that differ and how to mend them.
set -euo pipefail
src=$1
command -v clang-format >/dev/null || { echo "clang-format not installed (deploy/install-deps.sh)"; exit 1; }
cd "$src"
files=$( (git ls-files 'src/*.[ch]' 'include/*.[ch]' 'tests/*.[ch]' 'bench/*.[ch]' 2>/dev/null ||
          find src include tests bench -name '*.[ch]') | sort)
n=$(echo "$files" | wc -l)
[ "$n" -ge 100 ] || { echo "only $n files found: not a buckle tree?"; exit 1; }
bad=()
for f in $files; do
  clang-format --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if [ ${#bad[@]} -gt 0 ]; then
  printf 'not formatted: %s\n' "${bad[@]}"
  echo "mend with: clang-format -i ${bad[*]}"
  exit 1
fi
echo "clang-format: $n files formatted"
