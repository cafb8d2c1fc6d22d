#!/usr/bin/env bash
# Applies the house style (.clang-format, clang-format 14) to every C++ file git knows under src/,
# tests/ and bench/; with --check, changes nothing and fails listing the files that differ (ctest
# runs it as format.check, so the style stays applied).
#
#   scripts/format.sh          # format in place
#   scripts/format.sh --check  # exit 1 when a file is not formatted
set -euo pipefail
cd "$(dirname "$0")/.."
formatter=${CLANG_FORMAT:-clang-format-14}
mapfile -t files < <(git ls-files 'src/*.cc' 'src/*.h' 'tests/*.cc' 'tests/*.h' 'bench/*.cc' 'bench/*.h')
if [ "${1:-}" = "--check" ]; then
  unformatted=()
  for f in "${files[@]}"; do
    if ! "$formatter" --style=file "$f" | cmp -s - "$f"; then unformatted+=("$f"); fi
  done
  if [ ${#unformatted[@]} -gt 0 ]; then
    echo "format: ${#unformatted[@]} file(s) differ from .clang-format (scripts/format.sh fixes them):"
    printf '  %s\n' "${unformatted[@]}"
    exit 1
  fi
  echo "format: ${#files[@]} files follow .clang-format"
else
  "$formatter" --style=file -i "${files[@]}"
fi
