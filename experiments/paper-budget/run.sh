#!/usr/bin/env bash
# The paper's experiments at its budgets: end-to-end 30M steps, cross-track 10M, vertical-track 5M, `paper` preset
# (calm water), seeds 0-2, two trainings at a time; exported, logs copied to training/, and analysed by
# analyze.py. Run from the repository root after `make fmu runtime venv`; about 40 minutes per seed on the 2-core
# development machine (seeds 1 and 2 ran as two queues of their six trainings, train-seed1.log and train-seed2.log).
set -euo pipefail
export AUV_FMU=${AUV_FMU:-target/fmu/auv_fmu.fmu}
GYM=.venv/bin/auv-fmu-gym
HERE=experiments/paper-budget
SEEDS=${SEEDS:-0 1 2}
mkdir -p "$HERE/policies" "$HERE/training"
for SEED in $SEEDS; do
    done_all=1
    for a in PathFollowing CrossTrack VerticalTrack; do [ -f "runs/$a-paper-seed$SEED/run.json" ] || done_all=0; done
    if [ $done_all = 0 ]; then
        log=$HERE/train-seed$SEED.log; [ "$SEED" = 0 ] && log=$HERE/train-all.log
        $GYM train all --preset paper --seeds "$SEED" --jobs 2 --no-progress 2>&1 | tee "$log"
    fi
    for a in PathFollowing CrossTrack VerticalTrack; do
        short=$(case $a in PathFollowing) echo e2e;; CrossTrack) echo ct;; *) echo vt;; esac)
        # seed 0's files keep the names its first test flight recorded (test-flights.json)
        name=$short; [ "$SEED" = 0 ] || name=$short-seed$SEED
        $GYM export "runs/$a-paper-seed$SEED" "$HERE/policies/$name.json" >/dev/null
        mkdir -p "$HERE/training/$a-paper-seed$SEED"
        cp "runs/$a-paper-seed$SEED"/{run.json,validation.csv} "$HERE/training/$a-paper-seed$SEED/"
        gzip -c "runs/$a-paper-seed$SEED/progress.csv" > "$HERE/training/$a-paper-seed$SEED/progress.csv.gz"
    done
done
.venv/bin/python "$HERE/analyze.py"
