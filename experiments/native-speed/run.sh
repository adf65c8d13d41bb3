#!/usr/bin/env bash
# Real runs of `train ct --preset paper` (16 rollouts, 983,040 steps, four validation passes) on the FMPy vector
# environment and on the native one with 1 and 2 threads, one after the other on a quiet machine (issue 26).
# Writes runs/native-speed/{fmpy,native-1,native-2}/ and their wall times to experiments/native-speed/walls.txt.
set -euo pipefail
cd "$(dirname "$0")/../.."
GYM=".venv/bin/auv-fmu-gym"
: > experiments/native-speed/walls.txt
for lane in fmpy:1 native:1 native:2; do
  vector=${lane%%:*}; threads=${lane##*:}
  name=$vector; [ "$vector" = native ] && name=native-$threads
  out=runs/native-speed/$name
  rm -rf "$out"
  start=$(date +%s.%N)
  AUV_VECTOR=$vector AUV_VECTOR_THREADS=$threads $GYM train ct --preset paper --timesteps 983040 --seed 0 \
    --out "$out" --no-progress > "runs/native-speed-$name.log" 2>&1
  end=$(date +%s.%N)
  echo "$name $(echo "$end - $start" | bc)" >> experiments/native-speed/walls.txt
done
