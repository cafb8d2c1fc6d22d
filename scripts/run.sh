#!/usr/bin/env bash
# The main job. Sets up first (scripts/setup.sh), then, each announced with its expected time:
#   1. Table II (configs/table2.yaml): the headline at the paper's start protocol and the
#      uniform-start table, with plots, per-trial evidence, an OMPL export and filmstrips;
#   2. the fidelity study (configs/fidelity.yaml): the difficulty curve and the factor table,
#      whose curve and ranking then follow the two tables in results/table2/table2.md;
#   3. the calibration of the start protocol's k (configs/calibration.yaml), which checks that its
#      rule still gives the scenario files' k;
#   3b. generalisation (configs/generalisation.yaml): every strategy on 30 drawn girders like
#      map a and 30 like map b (families/*.yaml), pooled over the scenes;
#   4. the SFNN ablations (configs/ablation_dq.yaml, configs/ablation_objective.yaml);
#   5. a strategy written in Python beside the paper's four (configs/python_example.yaml,
#      examples/frontier_sfnn.py).
#
#   results/latest/<run>/   every file of each run, per-trial folders too (git-ignored)
#   results/<run>/          the reference copy kept in git: the tables, summary.csv, trials.csv,
#                           steps.csv, timing.csv, evidence.md, run.yaml, plots/ (and filmstrips/,
#                           difficulty.png, factors.md, calibration.md where the run has them)
#
# Every file but timing.csv, run.yaml and the timing plot comes out byte-identical on every run
# (for any thread count). scripts/run.sh --table2-only stops after step 1.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh

cli=build/bin/sfnn-bench
python=/usr/bin/python3  # Debian's, with matplotlib (not a virtualenv's)
threads=$(nproc)
seed=$(sed -n 's/^  seed: *\([0-9]*\).*/\1/p' configs/table2.yaml)

announce() {  # what, minutes on 2 cores
  echo
  echo "run: $1 (about $2 minutes on 2 cores; the bar below counts starts, then trials)"
}

# Runs configs/$1.yaml into results/latest/$1 and copies the reference files to results/$1.
run_config() {
  local run=$1 work=results/latest/$1 keep=results/$1
  rm -rf "$work"
  mkdir -p results/latest
  "$cli" run "configs/$run.yaml" --out "$work" --threads "$threads"
  rm -rf "$keep"
  mkdir -p "$keep"
  for file in table2.md summary.csv trials.csv steps.csv timing.csv run.yaml difficulty.csv \
              difficulty.md factors.md calibration.md; do
    if [[ -f "$work/$file" ]]; then cp "$work/$file" "$keep/"; fi
  done
  mkdir -p "$keep/starts"
  cp "$work"/starts/*.csv "$keep/starts/"
  rm -f "$keep"/starts/*.timing.csv
}

# Table II's report in results/ holds the fidelity study's curve and its factor ranking after
# its two tables, each section with the command that made it (the run's own table2.md stays as
# it was): the study's kept in results/fidelity, the reference until the study runs again, so
# that --table2-only leaves them in place.
table2_with_fidelity() {
  {
    cat results/latest/table2/table2.md
    if [[ -f results/fidelity/difficulty.md && -f results/fidelity/factors.md ]]; then
      echo
      cat results/fidelity/difficulty.md
      echo
      sed -n '/^## The factors, ranked$/,$p' results/fidelity/factors.md
    fi
  } > results/table2/table2.md.new
  mv results/table2/table2.md.new results/table2/table2.md
}

# The run's one page, results/$1/report.html, from the files kept there (once they are all in).
page() {
  "$cli" -q report "results/$1"
  echo "run: results/$1/report.html"
}

# Plots, per-trial evidence and the OMPL export of a run with a Table II.
report() {
  local run=$1 work=results/latest/$1 keep=results/$1
  "$python" scripts/plot_results.py "$work"
  "$python" scripts/trial_evidence.py "$work" \
    --strategy "$(sed -n 's/^  baseline: *\([a-z0-9_]*\).*/\1/p' "configs/$run.yaml")"
  "$cli" export --format ompl "$work" --out "$work/ompl/$run.log"
  mkdir -p "$keep/plots"
  cp "$work"/plots/*.png "$keep/plots/"
  cp "$work/evidence.md" "$keep/"
}

announce "Table II, at the paper's start protocol and from uniform starts (600 trials)" 5
run_config table2
report table2

# Trials replayed with snapshots (the run's own trial: same seed, start and strategy; the
# scenarios' own protocol, the headline's), chosen to show each way a trial ends: SFNN finding
# the tunnel on map b in 10 scans; SFNN rolling the camera through 20 scans on b and on d; NN
# finding the tunnel on b.
filmstrips=("girder_b sfnn 16" "girder_b sfnn 17" "replica_d sfnn 1" "girder_b nn 5")
mkdir -p results/table2/filmstrips
for trial in "${filmstrips[@]}"; do
  read -r map strategy start <<< "$trial"
  dir=results/latest/table2/filmstrips/${map}_${strategy}_start${start}
  "$cli" -q explore --scenario "configs/scenarios/$map.yaml" --strategy "$strategy" \
    --start "$start" --seed "$seed" --snapshots all --out "$dir"
  # The replay must be the run's trial, step for step.
  cmp "$dir/steps.csv" "results/latest/table2/trials/$map/$strategy/start_$start/steps.csv"
  cp "$dir/filmstrip.png" "results/table2/filmstrips/${map}_${strategy}_start${start}.png"
done
table2_with_fidelity
page table2
echo "run: Table II in results/table2/table2.md (every file in results/latest/table2/)"
[[ "${1:-}" == --table2-only ]] && exit 0

announce "the fidelity study: the difficulty curve and the factors (1880 trials)" 10
run_config fidelity
"$python" scripts/plot_fidelity.py results/latest/fidelity
cp results/latest/fidelity/difficulty.png results/fidelity/
"$python" scripts/trial_evidence.py results/latest/fidelity --strategy sfnn
cp results/latest/fidelity/evidence.md results/fidelity/
page fidelity
table2_with_fidelity
page table2

announce "the calibration of the start protocol's k (RAND on map a, 480 trials)" 4
run_config calibration
want=$(sed -n 's/^    near_feature: {steps: \([0-9]*\)}.*/\1/p' configs/scenarios/tunnel_a.yaml)
got=$(sed -n 's/^\*\*k = \([0-9]*\)\*\* on map a\./\1/p' results/calibration/calibration.md)
if [[ "$got" != "$want" ]]; then
  echo "run: the calibration's rule now gives k = ${got:-none}, the scenarios say k = $want:" \
       "results/calibration/calibration.md says why; the scenario files must follow the rule" >&2
  exit 1
fi
page calibration

announce "generalisation: every strategy on 60 drawn girders (900 trials)" 8
run_config generalisation
report generalisation
page generalisation

for run in ablation_dq ablation_objective; do
  announce "the SFNN ablation $run" 3
  run_config "$run"
  report "$run"
  page "$run"
done
announce "a Python strategy beside the paper's four (examples/frontier_sfnn.py, 300 trials)" 3
run_config python_example
report python_example
page python_example
echo "run: every result in results/ (every file in results/latest/)"
