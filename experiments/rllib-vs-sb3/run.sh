#!/usr/bin/env bash
# Issue 14: does RLlib's PPO train the cross-track agent as SB3's does? The `metres` preset (1M steps) on RLlib,
# seeds 0-2, through Ray Tune (configs/sweeps/ct-rllib.toml: one trial at a time, a learner and two env runners),
# against the SB3 runs of the same preset and seeds (experiments/metres-pairs: ct-seed0-2), each selected on the
# validation split by its own run, compared on the test split by analyze.py. Run from the repository root after
# `make fmu runtime venv` (the [ray] extra installed). As run: sweep.log.
set -euo pipefail
export AUV_FMU=${AUV_FMU:-target/fmu/auv_fmu.fmu}
GYM=.venv/bin/auv-fmu-gym
HERE=experiments/rllib-vs-sb3
SWEEP=runs/sweeps/ct-rllib
mkdir -p "$HERE/policies" "$HERE/training"

if [ ! -f "$SWEEP/summary.json" ]; then
    $GYM sweep configs/sweeps/ct-rllib.toml --out "$SWEEP" --overwrite >"$HERE/sweep.log" 2>&1
fi
cp "$SWEEP/summary.csv" "$HERE/sweep-summary.csv"
.venv/bin/python "$HERE/analyze.py" --sweep "$SWEEP"
