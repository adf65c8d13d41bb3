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
for variant in operational-history operational; do
    $GYM train ct --preset "metres-$variant" --seeds 0-4 --jobs 2 --no-progress | tee "$HERE/train-ct-$variant.log"
    $GYM train vt --preset "metres-gaussian-$variant" --seeds 0-4 --jobs 2 --no-progress | tee "$HERE/train-vt-$variant.log"
done
$GYM collect runs/CrossTrack-metres-operational*-seed* runs/VerticalTrack-metres-gaussian-operational*-seed* --into "$HERE"
