#!/usr/bin/env bash
# How the second round was launched (two training processes at a time): the co-trained agents once metres-gaussian
# seeds 0 and 1 had ended (seed 2 then trains beside them), the metres-gaussian runs resumed to 2M once all three
# had ended.
set -uo pipefail
cd "$(dirname "$0")/../.."
export AUV_FMU=${AUV_FMU:-${TMPDIR:-/tmp}/fmu12/auv_fmu.fmu}
GYM=.venv/bin/auv-fmu-gym
LOG=experiments/outtrack
(
    until [ -f runs/VerticalTrack-metres-gaussian-seed0/run.json ] && [ -f runs/VerticalTrack-metres-gaussian-seed1/run.json ]; do sleep 5; done
    $GYM train vt --preset metres-gaussian-co --seeds 0-2 --jobs 1 --no-progress > $LOG/train-gaussian-co.log 2>&1
) &
(
    until [ -f runs/VerticalTrack-metres-gaussian-seed0/run.json ] && [ -f runs/VerticalTrack-metres-gaussian-seed1/run.json ] && [ -f runs/VerticalTrack-metres-gaussian-seed2/run.json ]; do sleep 5; done
    for s in 0 1 2; do
        $GYM train vt --preset metres-gaussian --seed $s --resume --timesteps 2000000 --no-progress
    done > $LOG/train-gaussian-resume.log 2>&1
) &
wait
