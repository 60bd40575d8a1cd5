#!/usr/bin/env bash
# The 5 m/s chain of the adopted recipe (held teacher noise) timed alone on 2 threads with
# params.yaml's seed 1, as ../chain_5ms_seed1/ timed the learned-noise recipe: a second draw of the
# shipped 5 m/s policies, and the recipe's time per speed. ../one_speed_chain.sh does the work in
# DIR and carries its teacher checkpoint and log across sessions through checkpoint/.
#   run.sh DIR        start, or resume (a new DIR starts from checkpoint/ when it holds one)
#   run.sh DIR save   pause the running teacher, copy its checkpoint and the chain's log into
#                     checkpoint/, resume it (commit checkpoint/ before the session ends)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exec bash "$here/../one_speed_chain.sh" 5 "$1" 1 "$here/checkpoint" "${2:-}"
