#!/bin/bash
# The classical avoidance rule tuned on the colav suite's train split (150 Optuna trials, 40 train scenarios per
# level with obstacles), chosen on validation among the 5 best, written to policies/colav_classical.json; then
# the validation split flown by the PID path follower and the rule (validation.json, validation.txt).
# Usage: AUV_FMU=target/fmu/auv_fmu.fmu bash experiments/colav-classical/run.sh
set -euo pipefail
here=$(dirname "$0")
root=$here/../..
gym=$root/.venv/bin/auv-fmu-gym
runtime=$root/target/release/auv-policy-run
"$gym" tune-avoidance "$root/policies/colav_classical.json" --trials 150 --scenarios 40 --top 5 --no-progress \
	| tee "$here/tune.txt"
mv "$root/policies/colav_classical.trials.csv" "$here/trials.csv"
"$runtime" suite --suite colav --split validation --threads 2 --controller pid \
	--controller classical="$root/policies/colav_classical.json" --json "$here/validation.json" \
	| tee "$here/validation.txt"
