#!/usr/bin/env bash
# The probe as it ran: a clone of main with dagger.validation_episodes 100, the three DAggers side
# by side on 1 torch thread each (as the shipped ones ran), then each kept student scored over 300
# forests. Usage, from main's root with the venv on PATH: bash reports/exploration/dagger_validation/run.sh CLONE
set -euo pipefail
main=$(pwd) clone=$1
git clone -q "$main" "$clone"
cd "$clone"
sed -i 's/^  validation_episodes: 20 .*/  validation_episodes: 100  # each validation forest five times: 500 drones a score/' params.yaml
sed 's/^threads: 2 /threads: 1 /' params.yaml > /tmp/params-1thread.yaml
pids=()
for v in 3 5 7; do
  PYTHONPATH="$clone/src" replicate --params /tmp/params-1thread.yaml dagger --speed "$v" > "/tmp/dagger_$v.log" 2>&1 &
  pids+=($!)
done
for pid in "${pids[@]}"; do wait "$pid"; done
out="$main/reports/exploration/dagger_validation/scores"
mkdir -p "$out"
for v in 3 5 7; do
  cp "reports/training/dagger_${v}ms.json" "$out/record_dagger_${v}ms.json"
  cp "reports/curves/dagger_${v}ms.csv" "$out/curve_dagger_${v}ms.csv"
  PYTHONPATH="$clone/src" bash reports/exploration/evaluate_fresh.sh "data/models/student_${v}ms" "$v" "$out/student_${v}ms"
done
