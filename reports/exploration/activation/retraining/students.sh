#!/usr/bin/env bash
# The ReLU students one speed at a time, alone on params.yaml's 2 threads (run.sh runs the three side
# by side on 1 thread each): in a clone of main with ../relu_teacher.patch applied, DAgger from each
# ReLU teacher of teachers/ and the shipped pre-trained student, then scored like the teachers into
# scores/. A speed stopped midway starts again (DAgger checkpoints, 385 MB each, stay in the clone);
# one scored already is skipped.
# Usage: bash reports/exploration/activation/retraining/students.sh CLONE SPEED...
set -euo pipefail
main=$(cd "$(dirname "$0")/../../../.." && pwd)
here=$main/reports/exploration/activation/retraining
clone=$1
shift
if [ ! -d "$clone" ]; then
  git clone -q "$main" "$clone"
  git -C "$clone" apply "$here/../relu_teacher.patch"
fi
cd "$clone"
export PYTHONPATH="$clone/src" PATH="$main/.venv/bin:$PATH"  # the clone's code, main's venv
for v in "$@"; do
  if [ -f "$here/scores/student_${v}ms_seed1002.json" ]; then continue; fi
  rm -rf "data/models/teacher_${v}ms" && cp -r "$here/teachers/teacher_${v}ms" data/models/
  replicate dagger --speed "$v" >> "dagger_$v.log" 2>&1
  cp "reports/training/dagger_${v}ms.json" "$here/scores/record_dagger_${v}ms.json"
  cp "reports/curves/dagger_${v}ms.csv" "$here/scores/curve_dagger_${v}ms.csv"
  bash "$main/reports/exploration/evaluate_fresh.sh" "data/models/student_${v}ms" "$v" "$here/scores/student_${v}ms"
done
