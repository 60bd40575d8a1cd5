#!/usr/bin/env bash
# Adopt ent_coef 0.01 into main, once compare.py says both halves of the rule in ../README.md are
# met: `teacher.ent_coef: 0.01` in params.yaml; the teachers and students run.sh trained in CLONE
# become the teacher@v and dagger@v outputs, with their records and curves; `dvc commit` of those
# stages, `dvc repro` of what follows them (evaluation, density, Table II, figures); and the
# fresh-forest scores of reports/generalization/ from scores/, which were flown with the same
# commands as reports/generalization/run.sh. The scores and curves of the policies it replaces are
# kept first in shipped_ent0/. Not run: the students missed the rule (../README.md).
# Usage: bash reports/exploration/entropy/retraining/adopt.sh CLONE
set -euo pipefail
main=$(cd "$(dirname "$0")/../../../.." && pwd)
here=$main/reports/exploration/entropy/retraining
clone=$1
cd "$main"
mkdir -p "$here/shipped_ent0"
cp reports/eval/*.json reports/generalization/*.json reports/table2.md "$here/shipped_ent0/"
for v in 3 5 7; do
  for stage in teacher dagger; do cp "reports/curves/${stage}_${v}ms.csv" "$here/shipped_ent0/curve_${stage}_${v}ms.csv"; done
done
git apply --include=params.yaml "$here/../ent_coef_teacher.patch"
for v in 3 5 7; do
  for policy in teacher student; do
    rm -rf "data/models/${policy}_${v}ms"
    cp -r "$clone/data/models/${policy}_${v}ms" data/models/
    cp "$here/scores/${policy}_${v}ms_seed1001.json" "$here/scores/${policy}_${v}ms_seed1002.json" \
      reports/generalization/
  done
  for stage in teacher dagger; do
    cp "$clone/reports/training/${stage}_${v}ms.json" reports/training/
    cp "$clone/reports/curves/${stage}_${v}ms.csv" reports/curves/
  done
done
dvc commit -f teacher@3 teacher@5 teacher@7 dagger@3 dagger@5 dagger@7
dvc repro
dvc status
