#!/usr/bin/env bash
# Issue 14: does RLlib's PPO train the cross-track agent as SB3's does? The `metres` preset (1M steps) on RLlib,
# seeds 0-2 through Ray Tune (configs/sweeps/ct-rllib.toml: one trial at a time, a learner and two env runners), then
# seeds 3-4 (seeds-3-4.toml, the same layout, run when 3 seeds a side proved too few), against the SB3 runs of the
# same preset and seeds (experiments/metres-pairs: ct-seed0-4), each selected on the validation split by its own
# run, compared on the test split by analyze.py. Run from the repository root after `make fmu runtime venv` (the
# [ray] extra installed). As run: sweep.log, sweep-seeds-3-4.log.
set -euo pipefail
export AUV_FMU=${AUV_FMU:-target/fmu/auv_fmu.fmu}
GYM=.venv/bin/auv-fmu-gym
HERE=experiments/rllib-vs-sb3
mkdir -p "$HERE/policies" "$HERE/training"

sweep() {  # sweep FILE OUT LOG: run the sweep unless OUT holds its summary
    [ -f "$2/summary.json" ] || $GYM sweep "$1" --out "$2" --overwrite >"$HERE/$3" 2>&1
}
sweep configs/sweeps/ct-rllib.toml runs/sweeps/ct-rllib sweep.log
sweep "$HERE/seeds-3-4.toml" runs/sweeps/ct-rllib-seeds-3-4 sweep-seeds-3-4.log
cp runs/sweeps/ct-rllib/summary.csv "$HERE/sweep-summary.csv"
cp runs/sweeps/ct-rllib-seeds-3-4/summary.csv "$HERE/sweep-seeds-3-4-summary.csv"
.venv/bin/python "$HERE/analyze.py" --sweep runs/sweeps/ct-rllib --sweep runs/sweeps/ct-rllib-seeds-3-4
