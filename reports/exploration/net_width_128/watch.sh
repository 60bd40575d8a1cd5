#!/usr/bin/env bash
# Copy each teacher's resumable checkpoint as it passes 20, 40, 50, 65 and 80 M decisions (the
# marks where the shipped [256, 256] run was scored) and score the copy on the evaluation forests
# (probes_4/evaluate_checkpoint.py; its JSON records the checkpoint's real decision count). A mark
# already scored is skipped, so the watcher can be restarted with a resumed run.
# Usage, in the clone that run.sh trains in: bash .../watch.sh SCORES_DIR
set -euo pipefail
scores=$1
probes=$(cd "$(dirname "$0")/../probes_4" && pwd)
finished() { grep -l '"finished": true' .checkpoints/teacher_*ms/state.json 2>/dev/null | wc -l; }
while [ "$(finished)" -lt 3 ]; do
  for v in 3 5 7; do
    state=.checkpoints/teacher_${v}ms/state.json
    [ -f "$state" ] || continue
    n=$(python3 -c "import json; print(json.load(open('$state'))['interactions'])" 2>/dev/null) || continue
    for m in 20 40 50 65 80; do
      out=$scores/teacher_${v}ms_${m}M.json
      if [ "$n" -ge $((m * 1000000)) ] && [ ! -s "$out" ]; then
        copy=snapshots/teacher_${v}ms_${m}M
        mkdir -p snapshots  # the stage swaps its checkpoint folder atomically: retry a copy caught mid-swap
        until rm -rf "$copy" && cp -r ".checkpoints/teacher_${v}ms" "$copy" 2>/dev/null; do sleep 2; done
        PYTHONPATH="$probes:$PYTHONPATH" python "$probes/evaluate_checkpoint.py" "$v" "$copy" > "$out.tmp"
        mv "$out.tmp" "$out"
      fi
    done
  done
  sleep 60
done
