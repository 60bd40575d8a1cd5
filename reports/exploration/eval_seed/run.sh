#!/usr/bin/env bash
# The six shipped policies on Table II's own 100 evaluation forests, with the reset randomness of
# seeds 1001 and 1002 instead of the evaluate stage's seed 0 (each cylinder moved by up to +-1 m,
# each start by up to +-0.5 m, Sec. II-B's domain randomisation): how much of a Table II rate is
# that draw and how much the forests. Writes <policy>_<v>ms_seed<S>.json beside this script.
# Usage: bash reports/exploration/eval_seed/run.sh   (from the repository root, venv active)
set -euo pipefail
here=$(dirname "$0")
for v in 3 5 7; do
  for p in teacher student; do
    for s in 1001 1002; do
      replicate evaluate --policy "data/models/${p}_${v}ms" --speed "$v" --episodes 100 --seed "$s" \
        --forests data/forests/evaluation.npz --threads 2 --out "$here/${p}_${v}ms_seed$s.json"
    done
  done
done
