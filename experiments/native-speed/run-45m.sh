#!/usr/bin/env bash
# The paper's three budgets at once (45M steps: end to end 30M, cross-track 10M, vertical-track 5M), seed 0, two
# jobs on the two cores, on the native vector environment (one thread per job: train --jobs sets
# AUV_VECTOR_THREADS to the cores per job). Issue 26's target: at most 25 minutes (40.5 on FMPy).
set -euo pipefail
cd "$(dirname "$0")/../.."
start=$(date +%s)
AUV_VECTOR=native .venv/bin/auv-fmu-gym train all --preset paper --seeds 0 --jobs 2 --no-progress
echo "train all --preset paper --seeds 0 --jobs 2 on native: $(( $(date +%s) - start )) s" >> experiments/native-speed/walls.txt
