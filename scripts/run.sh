#!/usr/bin/env bash
# Sets up (scripts/setup.sh), then runs the main job into results/latest/.
#
# For now the main job is the sensor stage of the pipeline: a depth scan of every scene from its
# default view, ideal (Experiment 1) and, for the laboratory maps of Experiment 2, also with the
# structured-light noise model. Each scan folder holds depth.png, depth_preview.png, labels.png,
# labels_preview.png, cloud.pcd, camera.yaml and scan.yaml.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh

out=results/latest
rm -rf "$out"
mkdir -p "$out"
cli=build/bin/sfnn-bench
for scene in tunnel_a girder_b lab_c replica_d; do
  "$cli" scan --scene "scenes/$scene.yaml" --noise none --out "$out/$scene"
done
for scene in lab_c replica_d; do
  "$cli" scan --scene "scenes/$scene.yaml" --noise structured_light --seed 1 \
    --out "$out/${scene}_structured_light"
done
echo "run: results in $out/"
