#!/usr/bin/env bash
# Table II on a Slurm cluster: one shard of the trials per array task, then a merge.
#
#   sbatch --array=0-9 scripts/slurm/table2.sbatch            # 10 shards of configs/table2.yaml
#   # when the array is done (or chained: --dependency=afterok:<array job id>):
#   SHARDS=10 sbatch scripts/slurm/table2.sbatch merge
#
# Environment: CONFIG (default configs/table2.yaml), OUT (default results/runs/table2), SHARDS
# (the array's size; default the array's own count), SFNN_BENCH (default build/bin/sfnn-bench).
# Submit from the repository root after scripts/setup.sh has built it with the cluster's packages. A shard
# that was cut short (time limit, preemption) is finished by resubmitting the same task: --resume
# keeps its recorded trials. The merged trials.csv is byte-identical to a one-process run's.
#SBATCH --job-name=sfnn-table2
#SBATCH --cpus-per-task=2
#SBATCH --mem=2G
#SBATCH --time=00:30:00
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail
cd "${SLURM_SUBMIT_DIR:-$(dirname "$0")/../..}"
config=${CONFIG:-configs/table2.yaml}
out=${OUT:-results/runs/table2}
bench=${SFNN_BENCH:-build/bin/sfnn-bench}

if [[ "${1:-}" == merge ]]; then
  shards=${SHARDS:?set SHARDS to the array size}
  dirs=()
  for ((i = 0; i < shards; ++i)); do dirs+=("$out/shard_$i"); done
  "$bench" merge "${dirs[@]}" --out "$out/merged"
  exit 0
fi

shard=${SLURM_ARRAY_TASK_ID:?submit with --array=0-(N-1)}
shards=${SHARDS:-${SLURM_ARRAY_TASK_COUNT:?set SHARDS}}
mkdir -p "$out"
resume=()
[[ -e "$out/shard_$shard/config.yaml" ]] && resume=(--resume)
"$bench" run "$config" --out "$out/shard_$shard" --shard "$shard/$shards" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" "${resume[@]}"
