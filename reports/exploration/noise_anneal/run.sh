#!/usr/bin/env bash
# The held-noise teachers (main's recipe) continued from their 73 M-decision checkpoints (commit
# 91da18a, fixed_std/retraining/) to 100 M with log_std_decay.patch applied
# (`teacher.log_std_decay: 1.0`: over the last 20 M decisions, while Adam's step falls to 0, the
# held log std falls from -1.5 to -2.5), in a clone of main with `threads: 1`, SPEEDS (default
# "5 7") side by side; each teacher scored (evaluation forests, seeds 1001 and 1002) into scores/
# and copied into teachers/, then their students (DAgger from each and the shipped pre-trained
# student), scored the same way. Up to 80 M the runs are main's, so these teachers differ from the
# shipped ones only by the falling noise. Run again with the same clone to resume; `save` copies
# the clone's checkpoints into checkpoints/, from which a new clone resumes.
# Usage: bash reports/exploration/noise_anneal/run.sh CLONE [save]
set -euo pipefail
main=$(cd "$(dirname "$0")/../../.." && pwd)
here=$main/reports/exploration/noise_anneal
source "$main/reports/exploration/lib.sh"
export SPEEDS=${SPEEDS:-5 7}
clone=$1
if [ "${2:-}" = save ]; then
  save_checkpoints "$clone" "$here"
  exit
fi
make_clone "$clone" "$here/log_std_decay.patch" 1
use_clone "$clone"
hand_over_73M "$here" "$here/hand_over.py"
teachers_from_probes "$here" none
students "$here"
