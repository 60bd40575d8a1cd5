#!/usr/bin/env bash
# After dagger_snapshots.py and score_snapshots.sh: average the late snapshots
# (average_snapshots.py) and score the averages on fresh forests of seeds 1001 and 1002, and the
# students three selection rules keep (iterations 150, 160, 300) on seed 1002; two at a time.
# Usage: bash reports/exploration/dagger_selection/score_averages.sh OUT  (run from main's root)
set -euo pipefail
O=$1
for w in "150 300" "210 300" "260 300"; do
    python reports/exploration/dagger_selection/average_snapshots.py "$O" $w
done
ev() { replicate evaluate --policy "$1" --speed 5 --episodes 100 --seed "$2" --threads 1 --out "$3" > /dev/null 2>&1; }
(for a in 150-300 210-300 260-300; do ev $O/averages/iter_$a 1001 $O/scores/avg_${a}_seed1001.json; done) &
(for a in 150-300 210-300 260-300; do ev $O/averages/iter_$a 1002 $O/scores/avg_${a}_seed1002.json; done
 for i in 150 160 300; do ev $O/snapshots/iter_$i 1002 $O/scores/iter_${i}_seed1002.json; done) &
wait
