#!/usr/bin/env bash
# The longest functions under src/ (or the folders given), by lines from signature to closing
# brace, as Universal Ctags finds them (lambdas excluded). The house rule (issue 11): about 60
# lines at most, unless a hot loop reads better whole and says why.
#
#   scripts/longest_functions.sh          # the 10 longest in src/
#   N=30 scripts/longest_functions.sh src/perception bench
set -euo pipefail
cd "$(dirname "$0")/.."
folders=("$@")
if [ ${#folders[@]} -eq 0 ]; then folders=(src); fi
ctags -R --languages=C++ --kinds-C++=f --fields=+ne --output-format=u-ctags -o - "${folders[@]}" |
  awk -F'\t' '$1 !~ /^__anon/ {
      line = ""; end = ""; scope = "";
      for (i = 4; i <= NF; ++i) {
        if ($i ~ /^line:/) line = substr($i, 6);
        else if ($i ~ /^end:/) end = substr($i, 5);
        else if ($i ~ /^(class|struct|namespace):/) scope = substr($i, index($i, ":") + 1);
      }
      if (line != "" && end != "") {
        name = $1; sub(/^sfnn::/, "", scope); gsub(/__anon[0-9a-f]+/, "", scope); gsub(/::::/, "::", scope); sub(/::$/, "", scope);
        if (scope != "") name = scope "::" $1;
        printf "%5d  %s:%s  %s\n", end - line + 1, $2, line, name;
      }
    }' | sort -rn | head -n "${N:-10}"
