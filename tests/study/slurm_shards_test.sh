#!/usr/bin/env bash
# scripts/slurm/table2.sbatch as Slurm would run it (two array tasks, then the merge step), and
# the same shards through GNU parallel when it is installed: both merged trials.csv must equal a
# one-process run's byte for byte. Usage: slurm_shards_test.sh SFNN_BENCH
set -euo pipefail
bench=$(realpath "$1")
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/small.yaml" <<YAML
experiment:
  name: shards
  seed: 3
  maps:
    - {scenario: $root/configs/scenarios/lab_c.yaml, starts: 2}
  strategies: [sfnn, rand]
YAML
"$bench" -q run "$work/small.yaml" --out "$work/one" --threads 1
for task in 0 1; do
  SLURM_SUBMIT_DIR=$root SLURM_ARRAY_TASK_ID=$task SLURM_ARRAY_TASK_COUNT=2 SLURM_CPUS_PER_TASK=1 \
    CONFIG=$work/small.yaml OUT=$work/slurm SFNN_BENCH=$bench \
    bash "$root/scripts/slurm/table2.sbatch" > /dev/null 2>&1
done
SLURM_SUBMIT_DIR=$root SHARDS=2 OUT=$work/slurm SFNN_BENCH=$bench \
  bash "$root/scripts/slurm/table2.sbatch" merge > /dev/null 2>&1
cmp "$work/one/trials.csv" "$work/slurm/merged/trials.csv"
cmp "$work/one/summary.csv" "$work/slurm/merged/summary.csv"
if command -v parallel > /dev/null; then
  parallel -j2 "$bench" -q run "$work/small.yaml" --out "$work/par/shard_{}" --shard {}/2 ::: 0 1
  "$bench" -q merge "$work/par/shard_0" "$work/par/shard_1" --out "$work/par/merged"
  cmp "$work/one/trials.csv" "$work/par/merged/trials.csv"
  echo "slurm and parallel shards merge to the one-process run"
else
  echo "slurm shards merge to the one-process run (GNU parallel not installed: skipped)"
fi
