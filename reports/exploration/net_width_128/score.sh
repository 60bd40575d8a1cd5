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
bash "$(dirname "$0")/../evaluate_fresh.sh" "data/models/teacher_${v}ms" "$v" "$scores/teacher_${v}ms_100M"
