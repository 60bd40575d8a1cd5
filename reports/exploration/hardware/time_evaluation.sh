#!/usr/bin/env bash
# Time the evaluate and density stages of each speed, rerun as DVC runs them (2 threads, alone),
# in a clean clone of main with its venv: bash reports/exploration/hardware/time_evaluation.sh
# The stages rewrite their outputs; `git status` at the end lists any that came out different.
set -euo pipefail
cd "$(dirname "$0")/../../.."
test -z "$(git status --porcelain)" || { echo "error: run this in a clean clone" >&2; exit 1; }
for v in 3 5 7; do
  for stage in evaluate density; do
    start=$(date +%s.%N)
    dvc repro --single-item --force "$stage@$v" > "/tmp/time_${stage}_$v.log" 2>&1
    echo "$stage@$v $(python3 -c "print(round($(date +%s.%N) - $start, 1))") s"
  done
done
echo "outputs that differ from the committed ones:"; git status --short
dvc status
