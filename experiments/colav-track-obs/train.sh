#!/usr/bin/env bash
# Issue 44: colav-track whose agent sees its track errors (`colav-track-obs` in configs/ppo.toml, agent
# PathColavTrack, written down before it trained), seeds 0-4, two at a time; collected here with their records.
# analyze.py then judges it on the validation scenarios its checkpoints never saw and flies the test split once.
#
#   bash experiments/colav-track-obs/train.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
HERE=experiments/colav-track-obs
GYM=.venv/bin/auv-fmu-gym
$GYM train tcolav --preset colav-track-obs --seeds 0-4 --jobs 2 --no-progress | tee "$HERE/train.log"
$GYM collect runs/PathColavTrack-colav-track-obs-seed* --into "$HERE"
