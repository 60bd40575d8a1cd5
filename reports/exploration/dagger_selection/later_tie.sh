#!/usr/bin/env bash
# Retrain the three students with DAgger's later-tie rule (the latest of tied best validations is
# kept), each speed side by side on 1 torch thread as the shipped DAggers were, recorded as the
# pipeline's stages; then DVC runs everything after them and the students are scored on fresh
# forests. Usage, from main with the rule in src/replicate/training/dagger.py:
#   bash reports/exploration/dagger_selection/later_tie.sh
set -euo pipefail
cd "$(dirname "$0")/../../.."
sed 's/^threads: 2 /threads: 1 /' params.yaml > /tmp/params-1thread.yaml
pids=()
for v in 3 5 7; do
  replicate --params /tmp/params-1thread.yaml dagger --speed "$v" > "/tmp/dagger_$v.log" 2>&1 &
  pids+=($!)
done
for pid in "${pids[@]}"; do wait "$pid"; done
dvc commit -f dagger@3 dagger@5 dagger@7
dvc repro
bash reports/generalization/run.sh
dvc status
