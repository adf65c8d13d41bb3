#!/usr/bin/env bash
# Issue 44: colav-track-obs with the track term 10 times heavier (`colav-track-heavy` in configs/ppo.toml, agent
# PathColavTrack, reward track-heavy, written down before it trained), seeds 0-4, two at a time; collected here with
# their records. analyze.py then judges it on the validation scenarios its checkpoints never saw and flies the test
# split once.
#
#   bash experiments/colav-track-heavy/train.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
HERE=experiments/colav-track-heavy
GYM=.venv/bin/auv-fmu-gym
$GYM train tcolav --preset colav-track-heavy --seeds 0-4 --jobs 2 --no-progress | tee "$HERE/train.log"
$GYM collect runs/PathColavTrack-colav-track-heavy-seed* --into "$HERE"
