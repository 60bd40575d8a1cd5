#!/usr/bin/env bash
# The shipped recipe's 3 m/s chain (held teacher noise) timed alone on 2 threads in one sitting, with
# params.yaml as it is (seed 0): what `dvc repro --force` of the last untimed speed costs, and a draw of
# the shipped 3 m/s policies on 2 threads where they were trained on 1. ../one_speed_chain.sh does
# the work in DIR and can carry its teacher checkpoint and log across sessions through checkpoint/.
#   run.sh DIR        start, or resume (a new DIR starts from checkpoint/ when it holds one)
#   run.sh DIR save   pause the running teacher, copy its checkpoint and the chain's log into
#                     checkpoint/, resume it (commit checkpoint/ before the session ends)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exec bash "$here/../one_speed_chain.sh" 3 "$1" "" "$here/checkpoint" "${2:-}"
