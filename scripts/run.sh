#!/usr/bin/env bash
# Sets up (scripts/setup.sh), then runs the main job into results/latest/.
#
# Until the Table II trial runner exists, the main job is the pipeline it will drive, stage by
# stage, on every scene, and one trial of every strategy from each scenario's start 0:
#   <scene>/scan/           depth scan from the scene's default view (ideal, Experiment 1)
#   <scene>/detect/         planes and tunnel/manhole detections from the same view
#   <scene>/robot_detect/   the same from the climber's depth camera at its default pose
#   <scene>/noisy_detect/   structured-light noise (Experiment 2's sensor), lab maps c and d
#   girder_b/sweep/         detection precision and recall over 200 random views
#   <scene>/explore/<strategy>/  one exploration trial from start 0 (steps.csv, trial.yaml, ...)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh

out=results/latest
rm -rf "$out"
mkdir -p "$out"
cli=build/bin/sfnn-bench
for scene in tunnel_a girder_b lab_c replica_d; do
  "$cli" scan --scene "scenes/$scene.yaml" --out "$out/$scene/scan"
  "$cli" detect --scene "scenes/$scene.yaml" --out "$out/$scene/detect"
  "$cli" detect --scene "scenes/$scene.yaml" --robot robots/climber.urdf \
    --out "$out/$scene/robot_detect"
done
for scene in lab_c replica_d; do
  "$cli" detect --scene "scenes/$scene.yaml" --noise structured_light --seed 1 \
    --out "$out/$scene/noisy_detect"
done
"$cli" detect-sweep --scene scenes/girder_b.yaml --views 200 --seed 1 --out "$out/girder_b/sweep"
for scene in tunnel_a girder_b lab_c replica_d; do
  for strategy in sfnn rand nn nnb sampled_nbv; do
    "$cli" explore --scenario "configs/scenarios/$scene.yaml" --strategy "$strategy" --start 0 \
      --out "$out/$scene/explore/$strategy"
  done
done
echo "run: results in $out/"
