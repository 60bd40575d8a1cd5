#!/usr/bin/env bash
# Score a policy folder with `replicate evaluate` on the evaluation forests (evaluate@v's seed) and
# on fresh forests of the evaluation stream (seeds 1001 and 1002), 100 episodes each, 1 thread:
# writes OUT.json, OUT_seed1001.json and OUT_seed1002.json.
# Usage: bash reports/exploration/evaluate_fresh.sh POLICY_DIR SPEED OUT
set -euo pipefail
policy=$1 v=$2 out=$3
replicate evaluate --policy "$policy" --speed "$v" --episodes 100 --seed 0 \
  --forests data/forests/evaluation.npz --threads 1 --out "$out.json"
for seed in 1001 1002; do
  replicate evaluate --policy "$policy" --speed "$v" --episodes 100 --seed "$seed" \
    --threads 1 --out "${out}_seed$seed.json"
done
