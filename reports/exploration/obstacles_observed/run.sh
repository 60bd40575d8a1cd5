#!/usr/bin/env bash
# Three 20 M-decision probes of teacher@7, side by side on 1 torch thread each: the ten closest
# cylinders observed instead of six, seeds 0 and 1, and six cylinders with seed 1. Seed 0 with
# six cylinders is ../ppo_epochs/epochs3_20M/ (the same command without n_obstacles_observed).
# Outputs go to main's .checkpoints/obstacles_observed/ (ignored by git and DVC, resumable);
# finish.sh copies each probe's curve, record and score here.
set -euo pipefail
cd "$(dirname "$0")/../../.."
out=.checkpoints/obstacles_observed
mkdir -p "$out"
probe() {  # tag, overrides...
    local tag=$1; shift
    nohup .venv/bin/python reports/exploration/teacher_probe.py 7 20000000 1 "$out/$tag" \
        learning_rate_decay_timesteps=0 "$@" > "$out/$tag.log" 2>&1 &
}
probe k10_seed0 n_obstacles_observed=10
probe k10_seed1 n_obstacles_observed=10 seed=1
probe k6_seed1 seed=1
