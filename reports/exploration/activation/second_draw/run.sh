#!/usr/bin/env bash
# A second draw of the 5 m/s ReLU teacher: teacher@5 as params.yaml has it with ../relu_teacher.patch
# applied (`teacher.activation: relu`) and `seed: 1` instead of 0, nothing else changed, 100 M decisions
# from scratch, alone on params.yaml's 2 threads; then scored like the first draw (evaluation forests,
# seeds 1001 and 1002) into this folder, with the stage's record, curve and policy folder.
# Run again with the same CLONE to resume; `save` copies the clone's resumable checkpoint into
# checkpoint/ (commit it before a session ends); a new CLONE resumes from there.
# Usage: bash reports/exploration/activation/second_draw/run.sh CLONE [save]
set -euo pipefail
main=$(cd "$(dirname "$0")/../../../.." && pwd)
here=$main/reports/exploration/activation/second_draw
clone=$1
if [ "${2:-}" = save ]; then
  mkdir -p "$here/checkpoint"
  cp "$clone/.checkpoints/teacher_5ms"/{model.zip,state.json,vecnormalize.pkl} "$here/checkpoint/"
  exit 0
fi
if [ ! -d "$clone" ]; then
  git clone -q "$main" "$clone"
  git -C "$clone" apply "$here/../relu_teacher.patch"
  sed -i 's/^seed: 0$/seed: 1/' "$clone/params.yaml"
  grep -q '^seed: 1$' "$clone/params.yaml"
fi
cd "$clone"
export PYTHONPATH="$clone/src" PATH="$main/.venv/bin:$PATH"  # the clone's code, main's venv
if [ ! -f .checkpoints/teacher_5ms/state.json ] && [ -d "$here/checkpoint" ]; then
  mkdir -p .checkpoints/teacher_5ms && cp "$here/checkpoint"/* .checkpoints/teacher_5ms/
fi
replicate teacher --speed 5 >> teacher_5.log 2>&1
bash "$main/reports/exploration/evaluate_fresh.sh" data/models/teacher_5ms 5 "$here/score_teacher_5ms"
cp reports/training/teacher_5ms.json "$here/record_teacher_5ms.json"
cp reports/curves/teacher_5ms.csv "$here/curve_teacher_5ms.csv"
rm -rf "$here/teacher_5ms" && cp -r data/models/teacher_5ms "$here/"
