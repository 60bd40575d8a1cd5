#!/usr/bin/env bash
# After dagger_snapshots.py and score_snapshots.sh: average the late snapshots
# (average_snapshots.py) and score the averages on fresh forests of seeds 1001 and 1002, and the
# students ITER... (those the selection rules keep) on seed 1002; two at a time.
# Usage: bash reports/exploration/dagger_selection/score_averages.sh OUT SPEED ITER...  (from main's root)
set -euo pipefail
O=$1 v=$2
shift 2
for w in "150 300" "210 300" "260 300"; do
    python reports/exploration/dagger_selection/average_snapshots.py "$O" $w
done
ev() { replicate evaluate --policy "$1" --speed "$v" --episodes 100 --seed "$2" --threads 1 --out "$3" > /dev/null 2>&1; }
(for a in 150-300 210-300 260-300; do ev $O/averages/iter_$a 1001 $O/scores/avg_${a}_seed1001.json; done) &
(for a in 150-300 210-300 260-300; do ev $O/averages/iter_$a 1002 $O/scores/avg_${a}_seed1002.json; done
 for i in "$@"; do ev $O/snapshots/iter_$(printf %03d "$i") 1002 $O/scores/iter_$(printf %03d "$i")_seed1002.json; done) &
wait
