#!/usr/bin/env bash
# Issue 29 end to end (`make colav-learned`, about 55 minutes on 2 cores, 50 of them training): the ten trainings (train.sh), their logs
# and policies (collect.sh), the choice on the validation split, the chosen agent committed as policies/colav.json,
# the test split once per method, the figures. Run from the repository root after `make fmu runtime venv`.
set -euo pipefail
export AUV_FMU=${AUV_FMU:-target/fmu/auv_fmu.fmu}
HERE=experiments/colav-learned
bash $HERE/train.sh
bash $HERE/collect.sh
.venv/bin/python $HERE/analyze.py --stage validation
bash $HERE/collect.sh --commit
.venv/bin/python $HERE/figures.py --stage validation
.venv/bin/python $HERE/analyze.py --stage test
.venv/bin/python $HERE/figures.py --stage test
