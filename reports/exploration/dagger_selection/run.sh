#!/usr/bin/env bash
# The whole probe, as session 25 ran it (from main's root): dagger@5 with snapshots on 1 thread,
# each snapshot scored on seed 1001 beside it, then the averages; the outputs the README reads are
# copied to 5ms/. The checkpoint and the 18 MB snapshots stay in .checkpoints/ (ignored).
set -euo pipefail
cd "$(dirname "$0")/../../.."
O=.checkpoints/dagger_selection/dagger_5ms
mkdir -p "$O"
bash reports/exploration/dagger_selection/score_snapshots.sh "$O" 5 1001 &
python reports/exploration/dagger_selection/dagger_snapshots.py 5 "$O"
wait
bash reports/exploration/dagger_selection/score_averages.sh "$O"
here=reports/exploration/dagger_selection/5ms
mkdir -p "$here"
cp "$O/curve.csv" "$O/record.json" "$here/" && cp -r "$O/scores" "$here/"
python reports/exploration/dagger_selection/analyse.py "$here"
