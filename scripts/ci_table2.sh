#!/usr/bin/env bash
# The reduced Table II of CI (configs/table2_ci.yaml) and its regression thresholds
# (configs/thresholds.yaml); ctest runs it. Usage: scripts/ci_table2.sh [OUT_DIR [SFNN_BENCH]]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/ci_table2}
bench=${2:-build/bin/sfnn-bench}
rm -rf "$out"
"$bench" -q run configs/table2_ci.yaml --out "$out"
"$bench" check "$out" --thresholds configs/thresholds.yaml
