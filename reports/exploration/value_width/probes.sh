#!/usr/bin/env bash
# The three value-width probes of README.md: teacher@v as params.yaml has it, the critic [128, 128]
# instead of [256, 256], first 20 M decisions, side by side on 1 torch thread each (resumable:
# rerun to continue from each probe's checkpoint).
#
#     bash reports/exploration/value_width/probes.sh
set -euo pipefail
cd "$(dirname "$0")/../../.."
out=reports/exploration/value_width/probes_20M
mkdir -p "$out"
pids=()
for v in 3 5 7; do
  .venv/bin/python reports/exploration/teacher_probe.py "$v" 20000000 1 "$out/vf128_${v}ms" \
    learning_rate_decay_timesteps=0 value_arch=128,128 > "$out/vf128_${v}ms.log" 2>&1 &
  pids+=($!)
done
for pid in "${pids[@]}"; do wait "$pid"; done  # a failed probe fails the script (set -e)
