#!/usr/bin/env bash
# The paper's experiments at its budgets: end-to-end 30M steps, cross-track 10M, vertical-track 5M, `paper` preset
# (calm water), seed 0, two trainings at a time; exported and analysed by analyze.py. Run from the repository root
# after `make fmu runtime venv`; about 45 minutes on the 2-core development machine.
set -euo pipefail
export AUV_FMU=${AUV_FMU:-target/fmu/auv_fmu.fmu}
GYM=.venv/bin/auv-fmu-gym
HERE=experiments/paper-budget
SEED=${SEED:-0}
done_all=1
for a in PathFollowing CrossTrack VerticalTrack; do [ -f "runs/$a-paper-seed$SEED/run.json" ] || done_all=0; done
if [ $done_all = 0 ]; then
    $GYM train all --preset paper --seeds "$SEED" --jobs 2 --no-progress 2>&1 | tee "$HERE/train-all.log"
fi
mkdir -p "$HERE/policies" "$HERE/training"
for a in PathFollowing CrossTrack VerticalTrack; do
    short=$(case $a in PathFollowing) echo e2e;; CrossTrack) echo ct;; *) echo vt;; esac)
    $GYM export "runs/$a-paper-seed$SEED" "$HERE/policies/$short.json" >/dev/null
    mkdir -p "$HERE/training/$a-paper-seed$SEED"
    cp "runs/$a-paper-seed$SEED"/{run.json,validation.csv} "$HERE/training/$a-paper-seed$SEED/"
    gzip -c "runs/$a-paper-seed$SEED/progress.csv" > "$HERE/training/$a-paper-seed$SEED/progress.csv.gz"
done
.venv/bin/python "$HERE/analyze.py"
