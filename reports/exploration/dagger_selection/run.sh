#!/usr/bin/env bash
# The whole probe for one speed, as session 25 ran it (from main's root, the venv on PATH):
# dagger@v with snapshots on 1 thread, each snapshot scored on seed 1001 beside it, then the
# averages and the three rules' students on seed 1002; the outputs the README reads are copied
# to <v>ms/. The checkpoint and the 18 MB snapshots stay in .checkpoints/ (ignored).
# Usage: bash reports/exploration/dagger_selection/run.sh SPEED
set -euo pipefail
cd "$(dirname "$0")/../../.."
v=$1
O=.checkpoints/dagger_selection/dagger_${v}ms
here=reports/exploration/dagger_selection/${v}ms
mkdir -p "$O" "$here"
bash reports/exploration/dagger_selection/score_snapshots.sh "$O" "$v" 1001 &
python reports/exploration/dagger_selection/dagger_snapshots.py "$v" "$O"
wait
bash reports/exploration/dagger_selection/score_averages.sh "$O" "$v" \
    $(python reports/exploration/dagger_selection/analyse.py "$O" --rules)
cp "$O/curve.csv" "$O/record.json" "$here/" && cp -r "$O/scores" "$here/"
python reports/exploration/dagger_selection/analyse.py "$here" > "$here/analyse.txt"
