#!/usr/bin/env bash
# After train.sh: each run's logs into training/RUN/ (run.json, progress.csv, validation.csv, monitor.csv,
# train.log) and its best checkpoint (by its own validation score) exported to policies/PRESET-seedK.json.
# `collect.sh --commit` (after analyze.py --stage validation): the chosen seed as policies/colav.json and .onnx.
# RUNS (default runs/) is where train.sh wrote the runs.
set -euo pipefail
GYM=${GYM:-.venv/bin/auv-fmu-gym}
FMU=${AUV_FMU:-target/fmu/auv_fmu.fmu}
RUNS=${RUNS:-runs}
HERE=experiments/colav-learned
if [ "${1:-}" = --commit ]; then
    agent=$(.venv/bin/python -c "import json; print(json.load(open('$HERE/chosen.json'))['agent_file'])")
    run=$(.venv/bin/python -c "import json; print(json.load(open('$HERE/chosen.json'))['agent_run'])")
    $GYM --fmu "$FMU" export "$RUNS/$run" policies/colav --format both
    cmp <(.venv/bin/python -c "import json,sys; d=json.load(open('policies/colav.json')); print(json.dumps(d['layers']))") \
        <(.venv/bin/python -c "import json,sys; d=json.load(open('$agent')); print(json.dumps(d['layers']))")
    echo "policies/colav.json and .onnx: $run ($agent)"
    exit 0
fi
mkdir -p "$HERE/policies" "$HERE/training"
for preset in colav-paper colav-mix; do
    for seed in 0 1 2 3 4; do
        run=PathColav-$preset-seed$seed
        [ -f "$RUNS/$run/run.json" ] || { echo "$RUNS/$run: not trained (yet)"; continue; }
        mkdir -p "$HERE/training/$run"
        cp "$RUNS/$run"/{run.json,progress.csv,validation.csv,monitor.csv,train.log} "$HERE/training/$run/"
        $GYM --fmu "$FMU" export "$RUNS/$run" "$HERE/policies/$preset-seed$seed.json" >/dev/null
    done
done
cp "$RUNS/colav-trainings.log" "$HERE/training/" 2>/dev/null || true
ls "$HERE/policies"
