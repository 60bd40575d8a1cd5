#!/usr/bin/env bash
# Bring the second variant's run into main as the pipeline's stages: its params, its validation
# forests (the forests stage's command in the clone; training and evaluation forests byte for byte
# main's) and its three DAggers, recorded with `dvc commit`; then DVC runs everything after them
# and the students are scored on fresh forests. Usage, from main's root with the venv on PATH:
#   bash reports/exploration/dagger_validation/adopt.sh CLONE
set -euo pipefail
clone=$1
sed -i 's/^  n_validation: 20$/  n_validation: 100  # DAgger picks its student on these (README)/' params.yaml
sed -i 's/^  validation_episodes: 20 .*/  validation_episodes: 100  # one swarm in each validation forest: 500 drones a score/' params.yaml
git diff --quiet -- params.yaml && { echo "params.yaml unchanged: wrong pattern?"; exit 1; }
cmp -s "$clone/data/forests/train.npz" data/forests/train.npz
cmp -s "$clone/data/forests/evaluation.npz" data/forests/evaluation.npz
cp "$clone/data/forests/validation.npz" data/forests/validation.npz
for v in 3 5 7; do
  rm -rf "data/models/student_${v}ms"
  cp -r "$clone/data/models/student_${v}ms" data/models/
  cp "$clone/reports/training/dagger_${v}ms.json" reports/training/
  cp "$clone/reports/curves/dagger_${v}ms.csv" reports/curves/
done
dvc commit -f forests dagger@3 dagger@5 dagger@7
dvc repro
bash reports/generalization/run.sh
dvc status
