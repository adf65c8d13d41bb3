#!/usr/bin/env bash
# Issue 44, "learned avoidance that keeps its path": residuals on the tuned classical rule (`colav-residual` in
# configs/ppo.toml, written down before it trained), seeds 0-4, two at a time; exported here with their training
# records. analyze.py then chooses on the 50-scenario validation split and flies the test split once.
#
#   bash experiments/colav-residual/train.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
HERE=experiments/colav-residual
GYM=.venv/bin/auv-fmu-gym
$GYM train rcolav --preset colav-residual --seeds 0-4 --jobs 2 --no-progress | tee "$HERE/train.log"
$GYM collect runs/ResidualColav-colav-residual-seed* --into "$HERE"
