#!/usr/bin/env bash
# Issue 43, "policies that can adapt", the pair: cross-track and vertical-track agents trained on operational
# mismatch, feed-forward (`metres-operational`, `metres-gaussian-operational`) and with 0.8 s of history
# (`*-operational-history`), seeds 0-4 each (presets in configs/ppo.toml, written down before they trained);
# exported here with their training records. analyze.py then chooses on the validation split and flies the test
# split once per method.
#
#   bash experiments/adaptive-pair/run.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
HERE=experiments/adaptive-pair
GYM=.venv/bin/auv-fmu-gym
mkdir -p "$HERE/policies" "$HERE/training"
for variant in operational-history operational; do
    $GYM train ct --preset "metres-$variant" --seeds 0-4 --jobs 2 --no-progress | tee "$HERE/train-ct-$variant.log"
    $GYM train vt --preset "metres-gaussian-$variant" --seeds 0-4 --jobs 2 --no-progress | tee "$HERE/train-vt-$variant.log"
done
for run in runs/CrossTrack-metres-operational*-seed* runs/VerticalTrack-metres-gaussian-operational*-seed*; do
    [ -f "$run/run.json" ] || continue
    name=$(basename "$run")
    $GYM export "$run" "$HERE/policies/$name.json" >/dev/null
    mkdir -p "$HERE/training/$name"
    cp "$run"/{run.json,validation.csv} "$HERE/training/$name/"
    gzip -c "$run/progress.csv" > "$HERE/training/$name/progress.csv.gz"
done
