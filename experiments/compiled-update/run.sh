#!/usr/bin/env bash
# The compiled update against LeanPPO's (SB3's) over seeds: `bash experiments/compiled-update/run.sh IMPL` trains
# CrossTrack on `fast` (1M steps) and PathColav on `colav-paper` (3.0M steps, its curriculum), seeds 0-4, with
# ppo_impl IMPL (jax or lean) on the native vector environment (one thread), one run after another: run it once per
# IMPL, two at a time on two cores (or `run.sh IMPL CASE SEED...` for some of them: CASE ct or colav). Then
# `python experiments/compiled-update/summarize.py`.
set -euo pipefail
impl=${1:?usage: run.sh jax|lean [ct|colav SEED...]}
case=${2:-all}
seeds=${*:3}
seeds=${seeds:-0 1 2 3 4}
root=$(cd "$(dirname "$0")/../.." && pwd)
gym="$root/.venv/bin/auv-fmu-gym"
export AUV_VECTOR_THREADS=1
for spec in "CrossTrack fast ct" "PathColav colav-paper colav"; do
	set -- $spec
	if [ "$case" != all ] && [ "$case" != "$3" ]; then continue; fi
	for seed in $seeds; do
		out="$root/runs/compiled-update/$1-$2-$impl-seed$seed"
		if [ -f "$out/run.json" ]; then continue; fi
		"$gym" train "$1" --preset "$2" --seed "$seed" --out "$out" --overwrite --ppo-impl "$impl" --vector native \
			--no-progress
	done
done
