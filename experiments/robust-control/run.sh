#!/usr/bin/env bash
# Issue 25, "Robust control results": the learned methods trained over seeds 0-4 on randomized vehicles, sensors and
# actuators (the robust suite's conditions), exported here; then analyze.py chooses on the validation split and,
# once the choice is fixed, flies the robust suite's test split (each method once, recorded in test-flights.json).
#
#   AUV_FMU=target/fmu/auv_fmu.fmu bash experiments/robust-control/run.sh
#
# Methods (presets in configs/ppo.toml, each named there with why):
# - residual agents on the robust-tuned PID (`residual-robust`, rudder and elevator; seed 0 trained first, for
#   policies/residual_*.json; seeds 1-4 here);
# - the committed pair's presets with domain randomization (`metres-robust` cross-track, `metres-gaussian-robust`
#   vertical-track);
# - the committed nominal pair as the no-randomization ablation (policies/, trained before this issue).
set -euo pipefail
cd "$(dirname "$0")/../.."
HERE=experiments/robust-control
GYM=.venv/bin/auv-fmu-gym

$GYM train rr re --preset residual-robust --seeds 1-4 --jobs 2 --no-progress | tee "$HERE/train-residual.log"
$GYM train ct --preset metres-robust --seeds 0-4 --jobs 2 --no-progress | tee "$HERE/train-ct.log"
$GYM train vt --preset metres-gaussian-robust --seeds 0-4 --jobs 2 --no-progress | tee "$HERE/train-vt.log"

$GYM collect runs/ResidualRudder-residual-robust-seed* runs/ResidualElevator-residual-robust-seed* \
    runs/CrossTrack-metres-robust-seed* runs/VerticalTrack-metres-gaussian-robust-seed* --into "$HERE"
