#!/usr/bin/env bash
# Issue 44, "learned avoidance that keeps its path": colav-mix with the distance from the path in the reward
# (`colav-track` in configs/ppo.toml, written down before it trained), seeds 0-4, two at a time; exported here with
# their training records. analyze.py then judges it on the validation scenarios its checkpoints never saw and flies
# the test split once.
#
#   bash experiments/colav-track/train.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
HERE=experiments/colav-track
GYM=.venv/bin/auv-fmu-gym
$GYM train colav --preset colav-track --seeds 0-4 --jobs 2 --no-progress | tee "$HERE/train.log"
$GYM collect runs/PathColav-colav-track-seed* --into "$HERE"
