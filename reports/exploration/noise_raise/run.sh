#!/usr/bin/env bash
# The held-noise teachers (main's recipe) continued from their 73 M-decision checkpoints (commit
# 91da18a, fixed_std/retraining/) to 100 M with the held log std raised from -1.5 to -1.0 (sigma
# 0.37 instead of 0.22 of the 15 m/s^2 limit; log_std_raise.patch, hand_over.py), in a clone of main
# with THREADS (default 1) torch threads, SPEEDS (default "5 7") side by side; each teacher scored
# (evaluation forests, seeds 1001 and 1002) into scores/ and copied into teachers/, then their
# students (DAgger from each and the shipped pre-trained student), scored the same way. The control
# is ../noise_anneal/control/: main's recipe continued from the same checkpoints on a Zen 3 like
# this one. Run again with the same clone to resume; `save` copies the clone's checkpoints into
# checkpoints/, from which a new clone resumes.
# Usage: [SPEEDS=3 THREADS=2] bash reports/exploration/noise_raise/run.sh CLONE [save]
set -euo pipefail
main=$(cd "$(dirname "$0")/../../.." && pwd)
here=$main/reports/exploration/noise_raise
source "$main/reports/exploration/lib.sh"
export SPEEDS=${SPEEDS:-5 7}
clone=$1
if [ "${2:-}" = save ]; then
  save_checkpoints "$clone" "$here"
  exit
fi
make_clone "$clone" "$here/log_std_raise.patch" "${THREADS:-1}"
use_clone "$clone"
hand_over_73M "$here" "$here/hand_over.py"
teachers_from_probes "$here" none
students "$here"
