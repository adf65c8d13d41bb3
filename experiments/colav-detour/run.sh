#!/bin/bash
# Issue 44, the stronger classical rule: the rule with a memory of its detour, hysteresis on its end and a turn away
# when nothing is free (policy-runtime/src/detour.rs), tuned as the rule and the field were (experiments/colav-classical,
# experiments/colav-field): 150 Optuna trials on the first 40 train scenarios of intermediate, proficient, advanced
# and expert, the same score, the 5 best flown on the validation split (50 scenarios a level) and the best there
# written to policies/colav_detour.json. Then `analyze.py --stage validation` and, once, `--stage test`.
# Usage: bash experiments/colav-detour/run.sh (from the repository root, after make fmu runtime venv)
set -euo pipefail
here=$(dirname "$0")
root=$here/../..
gym=$root/.venv/bin/auv-fmu-gym
"$gym" tune-avoidance "$root/policies/colav_detour.json" --method detour --trials 150 --scenarios 40 --top 5 \
	--no-progress | tee "$here/tune.txt"
mv "$root/policies/colav_detour.trials.csv" "$here/trials.csv"
