#!/usr/bin/env bash
# The reduced Table II of CI (configs/table2_ci.yaml) and its regression thresholds
# (configs/thresholds.yaml); ctest runs it. Usage: scripts/ci_table2.sh [OUT_DIR [SFNN_BENCH]]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/ci_table2}
bench=${2:-build/bin/sfnn-bench}
rm -rf "$out"
"$bench" -q run configs/table2_ci.yaml --out "$out"
# No threshold is on time (configs/thresholds.yaml says why), so the same bounds hold under the
# sanitizers (scripts/test.sh --sanitize), where a step is several times slower.
"$bench" check "$out" --thresholds configs/thresholds.yaml
# The reduced run's trials are the reference run's (results/table2/) trial for trial on this
# machine. Elsewhere a trial may differ (Embree picks its ISA at run time, and a depth's last bits
# can move a plane fit), which the thresholds' margins absorb; so this is a note, not a failure.
if [[ -f results/table2/trials.csv ]]; then
  differ=$(tail -n +2 "$out/trials.csv" | grep -cvxFf results/table2/trials.csv || true)
  total=$(($(wc -l < "$out/trials.csv") - 1))
  if [[ "$differ" -gt 0 ]]; then
    echo "note: $differ of $total trials differ from results/table2/trials.csv (another machine's" \
         "floating point, or results/table2 is stale: scripts/run.sh remakes it)"
  else
    echo "all $total trials equal results/table2/trials.csv"
  fi
fi
