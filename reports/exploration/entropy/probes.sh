#!/usr/bin/env bash
# The three entropy probes of README.md: teacher@v as params.yaml has it with an entropy bonus,
# ent_coef 0.01 instead of Table I's 0.0, first 20 M decisions, side by side on 1 torch thread
# each (resumable: rerun to continue from each probe's checkpoint).
#
#     bash reports/exploration/entropy/probes.sh
set -euo pipefail
cd "$(dirname "$0")/../../.."
out=reports/exploration/entropy/probes_20M
mkdir -p "$out"
pids=()
for v in 3 5 7; do
  .venv/bin/python reports/exploration/teacher_probe.py "$v" 20000000 1 "$out/ent01_${v}ms" \
    learning_rate_decay_timesteps=0 ent_coef=0.01 > "$out/ent01_${v}ms.log" 2>&1 &
  pids+=($!)
done
for pid in "${pids[@]}"; do wait "$pid"; done  # a failed probe fails the script (set -e)
