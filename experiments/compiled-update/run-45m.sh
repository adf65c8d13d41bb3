#!/usr/bin/env bash
# The paper's three budgets at once (45M steps: end to end 30M, cross-track 10M, vertical-track 5M), seed 0, two
# jobs on the two cores, as a user runs it now: `train all --preset paper --seeds 0 --jobs 2` with the defaults
# (JaxPPO, the native vector environment, one thread per job). Issue 42's target: within 25 minutes (20 as a
# stretch; 33.7 on the native environment with LeanPPO, 40.5 on FMPy). The runs go to runs/ of a scratch folder;
# their run.json, progress.csv and validation.csv are copied into runs-45m/ beside this script.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
scratch=${SCRATCH:-$(mktemp -d)}
cd "$scratch"
start=$(date +%s)
"$root/.venv/bin/auv-fmu-gym" --fmu "$root/target/fmu/auv_fmu.fmu" train all --preset paper --seeds 0 --jobs 2 \
	--no-progress
wall=$(( $(date +%s) - start ))
echo "$(date -u +%F) train all --preset paper --seeds 0 --jobs 2 (defaults: JaxPPO, native): $wall s" >> "$here/walls.txt"
for run in runs/*-paper-seed0; do
	mkdir -p "$here/runs-45m/$(basename "$run")"
	cp "$run"/run.json "$run"/progress.csv "$run"/validation.csv "$here/runs-45m/$(basename "$run")/"
done
