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
source "$main/reports/exploration/lib.sh"
make_clone "$clone" "$here/../relu_teacher.patch" 2
use_clone "$clone"
for v in "$@"; do
  if [ -f "$here/scores/student_${v}ms_seed1002.json" ]; then continue; fi
  rm -rf "data/models/teacher_${v}ms" && cp -r "$here/teachers/teacher_${v}ms" data/models/
  replicate dagger --speed "$v" >> "dagger_$v.log" 2>&1
  score student "$here/scores" "$v"
done
