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
  # One clang-format for every file (one per file spent most of the check starting processes).
  if ! report=$("$formatter" --style=file --dry-run --Werror "${files[@]}" 2>&1); then
    mapfile -t unformatted < <(printf '%s\n' "$report" |
      sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' | sort -u)
    if [ ${#unformatted[@]} -eq 0 ]; then
      printf '%s\n' "$report"
      exit 1
    fi
    echo "format: ${#unformatted[@]} file(s) differ from .clang-format (scripts/format.sh fixes them):"
    printf '  %s\n' "${unformatted[@]}"
    exit 1
  fi
  echo "format: ${#files[@]} files follow .clang-format"
else
  "$formatter" --style=file -i "${files[@]}"
fi
