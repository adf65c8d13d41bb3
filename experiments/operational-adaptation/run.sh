#!/usr/bin/env bash
# Issue 43, "policies that can adapt": residual agents on the operational-tuned PID trained on operational mismatch,
# feed-forward (`residual-operational`) and with 0.8 s of history (`residual-operational-history`), seeds 0-4 each
# (presets in configs/ppo.toml, written down before they trained); exported here with their training records.
# analyze.py then chooses on the validation split and flies the test split once per method.
#
#   bash experiments/operational-adaptation/run.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
HERE=experiments/operational-adaptation
GYM=.venv/bin/auv-fmu-gym
for preset in residual-operational-history residual-operational; do
    $GYM train rr re --preset "$preset" --seeds 0-4 --jobs 2 --no-progress | tee "$HERE/train-$preset.log"
done
$GYM collect runs/ResidualRudder-residual-operational*-seed* runs/ResidualElevator-residual-operational*-seed* \
    --into "$HERE"
