#!/bin/bash
# Issue 44, the second classical avoidance: the potential field (policy-runtime/src/field.rs) tuned as the rule was
# (experiments/colav-classical): 150 Optuna trials on the first 40 train scenarios of intermediate, proficient,
# advanced and expert, the same score (failure rate + 0.002 x mean RMS e + RMS h), the 5 best flown on the
# validation split (50 scenarios a level, suites file version 4) and the best there written to
# policies/colav_field.json. Then `analyze.py --stage validation` and, once, `--stage test`.
# Usage: bash experiments/colav-field/run.sh (from the repository root, after make fmu runtime venv)
set -euo pipefail
here=$(dirname "$0")
root=$here/../..
gym=$root/.venv/bin/auv-fmu-gym
"$gym" tune-avoidance "$root/policies/colav_field.json" --method field --trials 150 --scenarios 40 --top 5 \
	--no-progress | tee "$here/tune.txt"
mv "$root/policies/colav_field.trials.csv" "$here/trials.csv"
