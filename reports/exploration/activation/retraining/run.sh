#!/usr/bin/env bash
# The ReLU teachers continued from their 20 M probes (../probes_20M/) to the teacher stage's 100 M
# decisions: a clone of main with ../relu_teacher.patch applied (`teacher.activation: relu`),
# `threads: 1`, the three speeds side by side; then each finished teacher scored on the evaluation
# forests and on fresh ones (seeds 1001, 1002) into scores/.
# Run again with the same clone to resume. `save` copies the clone's resumable checkpoints into
# checkpoints/ (commit them before a session ends); a new clone resumes from there, else it starts
# from the probes' 20 M checkpoints, handed to the stage by ../../ppo_epochs/adopt_probe_checkpoint.py.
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
for v in 3 5 7; do
  if [ -f ".checkpoints/teacher_${v}ms/state.json" ]; then continue; fi
  if [ -d "$here/checkpoints/teacher_${v}ms" ]; then
    mkdir -p ".checkpoints/teacher_${v}ms"
    cp "$here/checkpoints/teacher_${v}ms"/* ".checkpoints/teacher_${v}ms/"
  else
    python "$main/reports/exploration/ppo_epochs/adopt_probe_checkpoint.py" "$v" "$here/../probes_20M/relu_${v}ms"
  fi
done
pids=()
for v in 3 5 7; do
  replicate teacher --speed "$v" >> "teacher_$v.log" 2>&1 &
  pids+=($!)
done
for pid in "${pids[@]}"; do wait "$pid"; done  # a failed teacher stops the script here
mkdir -p "$here/scores"
for v in 3 5 7; do
  bash "$main/reports/exploration/evaluate_fresh.sh" "data/models/teacher_${v}ms" "$v" "$here/scores/teacher_${v}ms"
  cp "reports/training/teacher_${v}ms.json" "$here/scores/record_teacher_${v}ms.json"
  cp "reports/curves/teacher_${v}ms.csv" "$here/scores/curve_teacher_${v}ms.csv"
done
