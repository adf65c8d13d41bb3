#!/usr/bin/env bash
# Seed spread of the PID-assisted agents with the `fast` preset: CrossTrack and VerticalTrack, seeds 0-4, 1M steps
# each, flown alone (the PID on the other axis) on the standard suite's test split beside the PID.
# Run from the repository root after `make fmu runtime venv`; seed 0 comes from `make train` (runs/*-fast-seed0).
set -euo pipefail
export AUV_FMU=${AUV_FMU:-target/fmu/auv_fmu.fmu}
GYM=.venv/bin/auv-fmu-gym
HERE=experiments/fast-seeds
SEEDS=(0 1 2 3 4)
missing=()
for s in "${SEEDS[@]}"; do
    for a in CrossTrack VerticalTrack; do [ -f "runs/$a-fast-seed$s/run.json" ] || missing+=("$s"); done
done
if [ ${#missing[@]} -gt 0 ]; then
    $GYM train ct vt --preset fast --seeds "$(IFS=,; echo "${missing[*]}" | tr ',' '\n' | sort -u | paste -sd,)" --jobs 2
fi
mkdir -p "$HERE/policies" "$HERE/training"
controllers=(--controller pid)
for s in "${SEEDS[@]}"; do
    for a in CrossTrack VerticalTrack; do
        short=$([ $a = CrossTrack ] && echo ct || echo vt)
        $GYM export "runs/$a-fast-seed$s" "$HERE/policies/$short-seed$s.json" >/dev/null
        mkdir -p "$HERE/training/$a-fast-seed$s"
        cp "runs/$a-fast-seed$s"/{run.json,progress.csv,validation.csv} "$HERE/training/$a-fast-seed$s/"
        controllers+=(--controller "$short-seed$s=$HERE/policies/$short-seed$s.json")
    done
done
$GYM seal "$HERE" --method "fast pairs" "${controllers[@]:2}"  # not the PID
target/release/auv-policy-run suite --fmu "$AUV_FMU" --suite standard --split test --threads 2 \
    --condition random-calm --condition random-gauss-markov "${controllers[@]}" --json "$HERE/eval-full.json"
.venv/bin/python "$HERE/summarize.py" "$HERE/eval-full.json" "$HERE"
rm "$HERE/eval-full.json"   # 4 MB of rows; the summary keeps the statistics and the command recreates the rows
