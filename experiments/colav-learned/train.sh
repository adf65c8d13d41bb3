#!/usr/bin/env bash
# The ten collision-avoidance trainings of issue 29, two at a time on this 2-core machine, the longest first:
# colav-paper (the authors' curriculum, 3.0M steps) seeds 0-4, then colav-mix (ours, 1.5M steps) seeds 0-4.
# Each run is `auv-fmu-gym train colav --preset P --seed S` into runs/PathColav-P-seedS; its log beside it.
# Run from the repository root after `make fmu runtime venv`. AUV_TRAIN_JOBS sets the parallelism (default 2).
set -euo pipefail
GYM=${GYM:-.venv/bin/auv-fmu-gym}
FMU=${AUV_FMU:-target/fmu/auv_fmu.fmu}
jobs=()
for preset in colav-paper colav-mix; do
    for seed in 0 1 2 3 4; do
        [ -f "runs/PathColav-$preset-seed$seed/run.json" ] || jobs+=("$preset $seed")
    done
done
printf '%s\n' "${jobs[@]}" | OMP_NUM_THREADS=1 MKL_NUM_THREADS=1 xargs -P "${AUV_TRAIN_JOBS:-2}" -L 1 bash -c '
    out=runs/PathColav-$0-seed$1; mkdir -p "$out"
    start=$(date +%s)
    if '"$GYM"' --fmu '"$FMU"' train colav --preset "$0" --seed "$1" --out "$out" --overwrite --no-progress \
        > "$out/train.log" 2>&1; then status=ok; else status="failed ($?)"; fi
    echo "$(date -u +%FT%TZ) $0 seed $1: $status, $(( $(date +%s) - start )) s" | tee -a runs/colav-trainings.log'
