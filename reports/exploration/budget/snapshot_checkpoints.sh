#!/usr/bin/env bash
# Copy each running teacher's checkpoint once it has passed 10, 20 and 30 M decisions, so the
# budget's effect can be scored on the evaluation forests (probes_4/evaluate_checkpoint.py).
#   bash reports/exploration/budget/snapshot_checkpoints.sh /tmp/snapshots &   (from the repo root)
set -u
dest=${1:?destination folder}
mkdir -p "$dest"
while true; do
  for v in 3 5 7; do
    state=.checkpoints/teacher_${v}ms/state.json
    [ -f "$state" ] || continue
    n=$(python3 -c "import json; print(json.load(open('$state'))['interactions'])" 2>/dev/null || echo 0)
    for m in 10 20 30; do
      copy=$dest/${v}ms_${m}M
      if [ "$n" -ge $((m * 1000000)) ] && [ ! -d "$copy" ]; then
        cp -r ".checkpoints/teacher_${v}ms" "$copy" && echo "$(date -u) $copy $n"
      fi
    done
  done
  sleep 20
done
