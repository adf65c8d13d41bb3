#!/usr/bin/env bash
# Issue 12, "Out-track the PID": vertical-track agents of the presets below (configs/ppo.toml, each named there with
# why), paired with the committed cross-track agent (policies/ct.json: policies/cross_track.json at the start, the
# `metres` preset's seed 0), selected on the validation split and reported on the test split by analyze.py.
# Run from the repository root after `make fmu runtime venv`. As run (two training processes at a time on the
# 2-core machine, schedule.sh): train-*.log; the pilots stopped by hand (metres-gauss, metres-rate05,
# metres-rate2) are in their logs and training/, not retrained here.
set -euo pipefail
export AUV_FMU=${AUV_FMU:-target/fmu/auv_fmu.fmu}
GYM=.venv/bin/auv-fmu-gym
HERE=experiments/outtrack
mkdir -p "$HERE/policies" "$HERE/training"

keep() {  # keep RUN's best policy as policies/NAME.json and its logs as training/COPY/
    local run=$1 name=$2 copy=$3
    $GYM export "$run" "$HERE/policies/$name.json" >/dev/null
    mkdir -p "$HERE/training/$copy"
    cp "$run"/{run.json,validation.csv} "$run"/progress*.csv "$HERE/training/$copy/"
}

# 1. metres-gaussian, 1M steps, seeds 0-2 (exported before the resume below overwrites the run's best model).
for s in 0 1 2; do
    run=runs/VerticalTrack-metres-gaussian-seed$s
    if [ ! -f "$run/run.json" ]; then
        $GYM train vt --preset metres-gaussian --seed "$s" --no-progress
        keep "$run" "vt-gaussian1m-seed$s" "VerticalTrack-metres-gaussian-seed$s-1M"
    fi
done
# 2. metres-gaussian-co (co-trained with policies/ct.json on the rudder), 1M steps, seeds 0-2.
for s in 0 1 2; do
    run=runs/VerticalTrack-metres-gaussian-co-seed$s
    if [ ! -f "$run/run.json" ]; then
        $GYM train vt --preset metres-gaussian-co --seed "$s" --no-progress
        keep "$run" "vt-gaussian-co-seed$s" "VerticalTrack-metres-gaussian-co-seed$s"
    fi
done
# 3. metres-gaussian resumed to 2M steps (longer training; the best checkpoint over the 2M).
for s in 0 1 2; do
    run=runs/VerticalTrack-metres-gaussian-seed$s
    $GYM train vt --preset metres-gaussian --seed "$s" --resume --timesteps 2000000 --no-progress
    keep "$run" "vt-gaussian2m-seed$s" "VerticalTrack-metres-gaussian-seed$s"
done
# 4. metres-gaussian-co resumed to 2M steps.
for s in 0 1 2; do
    run=runs/VerticalTrack-metres-gaussian-co-seed$s
    $GYM train vt --preset metres-gaussian-co --seed "$s" --resume --timesteps 2000000 --no-progress
    keep "$run" "vt-gaussian-co2m-seed$s" "VerticalTrack-metres-gaussian-co-seed$s-2M"
done
# 5. metres-gaussian-wide, 1M steps, seeds 0-2.
for s in 0 1 2; do
    run=runs/VerticalTrack-metres-gaussian-wide-seed$s
    [ -f "$run/run.json" ] || $GYM train vt --preset metres-gaussian-wide --seed "$s" --no-progress
    keep "$run" "vt-gaussian-wide-seed$s" "VerticalTrack-metres-gaussian-wide-seed$s"
done
# Selection on validation, every pair on the test split, the statistics (results.md, seeds.json, chosen.json).
.venv/bin/python "$HERE/analyze.py" --stage validation
.venv/bin/python "$HERE/analyze.py" --stage test
# The chosen pair and the PID through the runtime's own table (test-chosen.txt, test-chosen.json).
read -r CTF VTF < <(.venv/bin/python -c "import json; c = json.load(open('$HERE/chosen.json')); print(c['cross_track'], c['vertical_track'])")
target/release/auv-policy-run suite --fmu "$AUV_FMU" --suite standard --split test --threads 2 --controller pid \
    --controller "pair=$CTF+$VTF" --json "$HERE/test-chosen.json" > "$HERE/test-chosen.txt"
gzip -f "$HERE/validation.json" "$HERE/statistics.json" "$HERE/test-chosen.json"
