#!/usr/bin/env bash
# Evaluate the shipped policies on fresh forests (seeds 1001, 1002), as the README's table.
# Usage: bash reports/generalization/run.sh [speeds...]   (default: 3 5 7)
set -euo pipefail
cd "$(dirname "$0")/../.."
for v in ${*:-3 5 7}; do
  for kind in teacher student; do
    for seed in 1001 1002; do
      replicate evaluate --policy "data/models/${kind}_${v}ms" --speed "$v" --episodes 100 \
        --seed "$seed" --threads 1 --out "reports/generalization/${kind}_${v}ms_seed${seed}.json"
    done
  done
done
