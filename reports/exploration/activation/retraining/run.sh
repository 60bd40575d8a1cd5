#!/usr/bin/env bash
# The ReLU teachers continued from their 20 M probes (../probes_20M/) to the teacher stage's 100 M
# decisions: a clone of main with ../relu_teacher.patch applied (`teacher.activation: relu`),
# `threads: 1`, the three speeds side by side; then each finished teacher scored on the evaluation
# forests and on fresh ones (seeds 1001, 1002) into scores/ and copied into teachers/ (commit both);
# then the ReLU students (DAgger from each ReLU teacher and the shipped pre-trained student, the three
# side by side on 1 thread each), scored the same way.
# Run again with the same clone to resume. `save` copies the clone's resumable teacher checkpoints
# into checkpoints/ (commit them before a session ends); a new clone resumes from there, else it
# starts from the probes' 20 M checkpoints, handed to the stage by ../../ppo_epochs/adopt_probe_checkpoint.py.
# A speed whose teacher is in teachers/ is not trained again. DAgger checkpoints (385 MB each) stay
# in the clone: a DAgger cut off with its clone starts again.
# Usage: bash reports/exploration/activation/retraining/run.sh CLONE [save]
set -euo pipefail
main=$(cd "$(dirname "$0")/../../../.." && pwd)
here=$main/reports/exploration/activation/retraining
clone=$1
if [ "${2:-}" = save ]; then
  for v in 3 5 7; do
    mkdir -p "$here/checkpoints/teacher_${v}ms"
    cp "$clone/.checkpoints/teacher_${v}ms"/{model.zip,state.json,vecnormalize.pkl} "$here/checkpoints/teacher_${v}ms/"
  done
  exit 0
fi
if [ ! -d "$clone" ]; then
  git clone -q "$main" "$clone"
  git -C "$clone" apply "$here/../relu_teacher.patch"
  sed -i 's/^threads: 2 /threads: 1 /' "$clone/params.yaml"
fi
cd "$clone"
export PYTHONPATH="$clone/src" PATH="$main/.venv/bin:$PATH"  # the clone's code, main's venv
# Run stage $1 for speeds $2... side by side; a failed one stops the script (a plain `wait` would not).
side_by_side() {
  local stage=$1 pids=() v pid
  shift
  for v in "$@"; do
    replicate "$stage" --speed "$v" >> "${stage}_$v.log" 2>&1 &
    pids+=($!)
  done
  for pid in "${pids[@]}"; do wait "$pid"; done
}
# Score policy $1 (teacher or student) at speed $2 into scores/, with its stage's record and curve.
score() {
  local stage=$1
  [ "$1" = student ] && stage=dagger
  bash "$main/reports/exploration/evaluate_fresh.sh" "data/models/$1_$2ms" "$2" "$here/scores/$1_$2ms"
  cp "reports/training/${stage}_$2ms.json" "$here/scores/record_${stage}_$2ms.json"
  cp "reports/curves/${stage}_$2ms.csv" "$here/scores/curve_${stage}_$2ms.csv"
}
mkdir -p "$here/scores" "$here/teachers"
to_train=()
for v in 3 5 7; do
  if [ -d "$here/teachers/teacher_${v}ms" ]; then
    rm -rf "data/models/teacher_${v}ms" && cp -r "$here/teachers/teacher_${v}ms" data/models/
    continue
  fi
  to_train+=("$v")
  if [ -f ".checkpoints/teacher_${v}ms/state.json" ]; then continue; fi
  if [ -d "$here/checkpoints/teacher_${v}ms" ]; then
    mkdir -p ".checkpoints/teacher_${v}ms"
    cp "$here/checkpoints/teacher_${v}ms"/* ".checkpoints/teacher_${v}ms/"
  else
    python "$main/reports/exploration/ppo_epochs/adopt_probe_checkpoint.py" "$v" "$here/../probes_20M/relu_${v}ms"
  fi
done
if [ ${#to_train[@]} -gt 0 ]; then side_by_side teacher "${to_train[@]}"; fi
for v in "${to_train[@]}"; do
  score teacher "$v"
  cp -r "data/models/teacher_${v}ms" "$here/teachers/"  # last, once scored: a rerun skips this teacher
done
side_by_side dagger 3 5 7
for v in 3 5 7; do score student "$v"; done
