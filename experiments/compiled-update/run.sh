#!/usr/bin/env bash
# The compiled update against LeanPPO's (SB3's) over seeds: `bash experiments/compiled-update/run.sh IMPL` trains
# CrossTrack on `fast` (1M steps) and PathColav on `colav-paper` (3.0M steps, its curriculum), seeds 0-4, with
# ppo_impl IMPL (jax or lean) on the native vector environment (one thread), one run after another: run it once per
# IMPL, two at a time on two cores. Then `python experiments/compiled-update/summarize.py`.
set -euo pipefail
impl=${1:?usage: run.sh jax|lean}
root=$(cd "$(dirname "$0")/../.." && pwd)
gym="$root/.venv/bin/auv-fmu-gym"
export AUV_VECTOR_THREADS=1
for spec in "CrossTrack fast" "PathColav colav-paper"; do
	set -- $spec
	for seed in 0 1 2 3 4; do
		out="$root/runs/compiled-update/$1-$2-$impl-seed$seed"
		if [ -f "$out/run.json" ]; then continue; fi
		"$gym" train "$1" --preset "$2" --seed "$seed" --out "$out" --overwrite --ppo-impl "$impl" --vector native \
			--no-progress
	done
done
