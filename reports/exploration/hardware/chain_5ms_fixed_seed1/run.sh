#!/usr/bin/env bash
# The 5 m/s chain of the adopted recipe (held teacher noise) timed alone on 2 threads with
# params.yaml's seed 1, as ../chain_5ms_seed1/ timed the learned-noise recipe: a second draw of the
# shipped 5 m/s policies, and the recipe's time per speed. ../one_speed_chain.sh does the work in
# DIR; this script carries its teacher checkpoint and log across sessions through checkpoint/.
#   run.sh DIR        start, or resume (a new DIR starts from checkpoint/ when it holds one)
#   run.sh DIR save   pause the running teacher, copy its checkpoint and the chain's log into
#                     checkpoint/, resume it (commit checkpoint/ before the session ends)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
main=$(cd "$here/../../../.." && pwd)
dir=$1
saved=$here/checkpoint
if [ "${2:-}" = save ]; then
  pids=$(pgrep -f "replicate teacher --speed 5" || true)
  [ -n "$pids" ] && kill -STOP $pids
  mkdir -p "$saved"
  cp "$dir/.checkpoints/teacher_5ms"/{model.zip,state.json,vecnormalize.pkl} "$dir/chain_5ms.log" "$saved/"
  [ -n "$pids" ] && kill -CONT $pids
  exit 0
fi
if [ ! -d "$dir/.git" ] && [ -f "$saved/state.json" ]; then
  git clone -q "$main" "$dir"
  sed -i "s/^seed: [0-9]*$/seed: 1/" "$dir/params.yaml"
  (cd "$dir" && bash setup.sh > setup.log 2>&1)
  mkdir -p "$dir/.checkpoints/teacher_5ms"
  cp "$saved"/{model.zip,state.json,vecnormalize.pkl} "$dir/.checkpoints/teacher_5ms/"
  cp "$saved/chain_5ms.log" "$dir/"
  echo "resumed in a new clone from checkpoint/ (saved $(date -r "$saved/state.json" -u +%FT%TZ))" >> "$dir/chain_5ms.log"
fi
bash "$main/reports/exploration/hardware/one_speed_chain.sh" 5 "$dir" 1
