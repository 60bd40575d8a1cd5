#!/usr/bin/env bash
# Score every snapshot of dagger_snapshots.py on fresh forests (the evaluation stream, seed SEED,
# 100 episodes, 1 thread) as it appears, until the run's record.json is written and all are scored.
# Usage: bash reports/exploration/dagger_selection/score_snapshots.sh OUT SPEED SEED
set -euo pipefail
out=$1 v=$2 seed=$3
mkdir -p "$out/scores"
while true; do
    done_training=$([ -f "$out/record.json" ] && echo 1 || echo 0)
    for snap in "$out"/snapshots/iter_*; do
        [ -f "$snap/meta.json" ] || continue
        score="$out/scores/$(basename "$snap")_seed$seed.json"
        [ -f "$score" ] || replicate evaluate --policy "$snap" --speed "$v" --episodes 100 \
            --seed "$seed" --threads 1 --out "$score"
    done
    [ "$done_training" = 1 ] && break
    sleep 30
done
