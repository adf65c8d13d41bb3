#!/usr/bin/env bash
# PID-assisted pairs with the reward's track errors in metres (`metres` preset): CrossTrack and VerticalTrack,
# seeds 0-4, 1M steps each, selected on validation tracking; flown as pairs on the standard suite's test split
# beside the paper's PID, the tuned PID (policies/pid_tuned.json, `make pid-tuned`) and the paper-reward pairs of
# experiments/fast-seeds, and with the metres-smooth vertical-track agents where trained. Run from the repository
# root after `make fmu runtime venv`.
set -euo pipefail
export AUV_FMU=${AUV_FMU:-target/fmu/auv_fmu.fmu}
GYM=.venv/bin/auv-fmu-gym
HERE=experiments/metres-pairs
SEEDS=(0 1 2 3 4)
missing=()
for s in "${SEEDS[@]}"; do
    for a in CrossTrack VerticalTrack; do [ -f "runs/$a-metres-seed$s/run.json" ] || missing+=("$s"); done
done
if [ ${#missing[@]} -gt 0 ]; then
    $GYM train ct vt --preset metres --seeds "$(printf '%s\n' "${missing[@]}" | sort -u | paste -sd,)" --jobs 2 \
        --no-progress
fi
[ -f policies/pid_tuned.json ] || { echo "policies/pid_tuned.json missing: run make pid-tuned" >&2; exit 1; }
mkdir -p "$HERE/policies" "$HERE/training"
for s in "${SEEDS[@]}"; do
    for a in CrossTrack VerticalTrack; do
        short=$([ $a = CrossTrack ] && echo ct || echo vt)
        $GYM export "runs/$a-metres-seed$s" "$HERE/policies/$short-seed$s.json" >/dev/null
        mkdir -p "$HERE/training/$a-metres-seed$s"
        cp "runs/$a-metres-seed$s"/{run.json,progress.csv,validation.csv} "$HERE/training/$a-metres-seed$s/"
    done
done
# The metres-smooth vertical-track agents trained so far (`train vt --preset metres-smooth --seeds 0-2`).
for run in runs/VerticalTrack-metres-smooth-seed*; do
    [ -f "$run/run.json" ] || continue
    s=${run##*seed}
    $GYM export "$run" "$HERE/policies/vt-smooth-seed$s.json" >/dev/null
    mkdir -p "$HERE/training/$(basename "$run")"
    cp "$run"/{run.json,validation.csv} "$run"/progress*.csv "$HERE/training/$(basename "$run")/"  # resumed: two CSVs
done
.venv/bin/python "$HERE/analyze.py" --stage validation
.venv/bin/python "$HERE/analyze.py" --stage test
