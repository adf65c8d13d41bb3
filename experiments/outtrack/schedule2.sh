#!/usr/bin/env bash
# The third round (two training processes at a time): once the co-trained agents had ended, each resumed to 2M
# steps; once the metres-gaussian resumes had ended, metres-gaussian-wide seeds 0-2 (1M).
set -uo pipefail
cd "$(dirname "$0")/../.."
export AUV_FMU=${AUV_FMU:-${TMPDIR:-/tmp}/fmu12/auv_fmu.fmu}
GYM=.venv/bin/auv-fmu-gym
LOG=experiments/outtrack
gaussian_2m() { grep -q '"timesteps": 20' "runs/VerticalTrack-metres-gaussian-seed$1/run.json" 2>/dev/null; }
(
    until [ -f runs/VerticalTrack-metres-gaussian-co-seed2/run.json ]; do sleep 5; done
    for s in 0 1 2; do
        $GYM export "runs/VerticalTrack-metres-gaussian-co-seed$s" "$LOG/policies/vt-gaussian-co-seed$s.json"
        $GYM train vt --preset metres-gaussian-co --seed $s --resume --timesteps 2000000 --no-progress
    done > $LOG/train-gaussian-co-resume.log 2>&1
) &
(
    until gaussian_2m 0 && gaussian_2m 1 && gaussian_2m 2; do sleep 5; done
    $GYM train vt --preset metres-gaussian-wide --seeds 0-2 --jobs 1 --no-progress > $LOG/train-gaussian-wide.log 2>&1
) &
wait
