#!/usr/bin/env bash
# Once teacher@v has written its policy and record (in the clone run.sh trains in), score it with
# `replicate evaluate` on the evaluation forests (evaluate@v's seed) and on fresh forests (seeds
# 1001 and 1002), and copy its stage record. Usage, in the clone: bash .../score.sh V SCORES_DIR
set -euo pipefail
v=$1 scores=$2
# The clone's record starts as main's: wait for the one written after this run's params.
until [ "reports/training/teacher_${v}ms.json" -nt params-w128.yaml ] \
  && ! pgrep -f "teacher --speed $v\$" > /dev/null; do sleep 30; done
cp "reports/training/teacher_${v}ms.json" "$scores/record_teacher_${v}ms.json"
replicate evaluate --policy "data/models/teacher_${v}ms" --speed "$v" --episodes 100 --seed 0 \
  --forests data/forests/evaluation.npz --threads 1 --out "$scores/teacher_${v}ms_100M.json"
for seed in 1001 1002; do
  replicate evaluate --policy "data/models/teacher_${v}ms" --speed "$v" --episodes 100 --seed "$seed" \
    --threads 1 --out "$scores/teacher_${v}ms_100M_seed$seed.json"
done
