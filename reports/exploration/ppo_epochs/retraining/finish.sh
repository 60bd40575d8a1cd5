#!/usr/bin/env bash
# Finish the retraining: the three teachers to their budget and the three DAggers, each stage's
# speeds side by side on 1 torch thread apiece (as main's were), recorded as the pipeline's
# stages; then DVC runs everything after them (evaluate, density, table2, figures), and the
# shipped policies are scored on fresh forests. Every step resumes from its checkpoints.
# Usage, in a clone of main with this folder's params.yaml in place and the teachers' checkpoints
# (this folder's checkpoints/ as of commit 4b8d106) in .checkpoints/ (README):
#   bash reports/exploration/ppo_epochs/retraining/finish.sh
set -euo pipefail
cd "$(dirname "$0")/../../../.."
R=reports/exploration/ppo_epochs/retraining
cmp params.yaml "$R/params.yaml"
sed 's/^threads: 2 /threads: 1 /' params.yaml > /tmp/params-1thread.yaml

# Run one stage for the three speeds side by side, 1 torch thread each; a failure stops here.
side_by_side() {
  local pids=() v pid
  for v in 3 5 7; do
    replicate --params /tmp/params-1thread.yaml "$1" --speed "$v" > "/tmp/$1_$v.log" 2>&1 &
    pids+=($!)
  done
  for pid in "${pids[@]}"; do wait "$pid"; done
  dvc commit -f "$1@3" "$1@5" "$1@7"
}

# A teacher whose checkpoint is at the budget only writes its outputs; one short of it resumes.
side_by_side teacher
side_by_side dagger
dvc repro
bash reports/generalization/run.sh
dvc status
