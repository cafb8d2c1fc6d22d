#!/usr/bin/env bash
# The main job: the paper's Table II (configs/table2.yaml) and the two SFNN ablations, with their
# plots, per-trial evidence and a few filmstrips. Sets up first (scripts/setup.sh).
#
#   results/latest/<run>/   every file of each run, per-trial folders too (git-ignored)
#   results/<run>/          the reference copy kept in git: table2.md, summary.csv, trials.csv,
#                           steps.csv, timing.csv, evidence.md, run.yaml, plots/, filmstrips/
#
# trials.csv, steps.csv, summary.csv, table2.md and evidence.md come out byte-identical on every
# run (for any thread count); timing.csv, run.yaml and the timing plot are this machine's.
# About 6 minutes on 2 cores after the build. scripts/run.sh --table2-only skips the ablations.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh

cli=build/bin/sfnn-bench
python=/usr/bin/python3  # Debian's, with matplotlib (not a virtualenv's)
threads=$(nproc)
runs=(table2)
[[ "${1:-}" == --table2-only ]] || runs+=(ablation_dq ablation_objective)

# Trials replayed with snapshots (the run's own trial: same seed, start and strategy), chosen
# to show each way a trial ends on map b: found by SFNN; SFNN stuck rolling the camera about its
# axis (joint 7 alone in every move); no plane in the start scan, so no candidate; the sampled
# NBV baseline finding it from a start where SFNN did not.
filmstrips=("girder_b sfnn 2" "girder_b sfnn 9" "girder_b sfnn 1" "girder_b sampled_nbv 3")

for run in "${runs[@]}"; do
  work=results/latest/$run
  keep=results/$run
  rm -rf "$work"
  mkdir -p results/latest
  "$cli" run "configs/$run.yaml" --out "$work" --threads "$threads"
  "$python" scripts/plot_results.py "$work"
  "$python" scripts/trial_evidence.py "$work" --strategy "$(sed -n 's/^  baseline: *\([a-z0-9_]*\).*/\1/p' "configs/$run.yaml")"
  "$cli" export --format ompl "$work" --out "$work/ompl/$run.log"

  rm -rf "$keep"
  mkdir -p "$keep/plots"
  cp "$work"/{table2.md,summary.csv,trials.csv,steps.csv,timing.csv,evidence.md,run.yaml} "$keep"/
  cp "$work"/plots/*.png "$keep/plots/"
done

mkdir -p results/table2/filmstrips
seed=$(sed -n 's/^  seed: *\([0-9]*\).*/\1/p' configs/table2.yaml)
for trial in "${filmstrips[@]}"; do
  read -r map strategy start <<< "$trial"
  dir=results/latest/table2/filmstrips/${map}_${strategy}_start${start}
  "$cli" -q explore --scenario "configs/scenarios/$map.yaml" --strategy "$strategy" \
    --start "$start" --seed "$seed" --snapshots all --out "$dir"
  # The replay must be the run's trial, step for step.
  cmp "$dir/steps.csv" "results/latest/table2/trials/$map/$strategy/start_$start/steps.csv"
  cp "$dir/filmstrip.png" "results/table2/filmstrips/${map}_${strategy}_start${start}.png"
done

echo "run: Table II in results/table2/table2.md (every file in results/latest/)"
