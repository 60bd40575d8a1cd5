#!/usr/bin/env bash
# The control for run.sh: main's recipe itself (noise held to the end) continued from the same 73 M
# checkpoints (commit 91da18a) to 100 M, in a clone of main with `threads: 1`, SPEEDS (default
# "5 7") side by side, each teacher scored like run.sh's into control/scores/. The shipped teachers
# are this same continuation made on other machines, so the two differ only by floating point:
# how far apart they land is how much a continuation from 73 M moves by chance. With `students`,
# then DAgger from each control teacher and the shipped pre-trained student, scored the same way.
# Usage: bash reports/exploration/noise_anneal/control.sh CLONE [students]
set -euo pipefail
main=$(cd "$(dirname "$0")/../../.." && pwd)
here=$main/reports/exploration/noise_anneal/control
source "$main/reports/exploration/lib.sh"
export SPEEDS=${SPEEDS:-5 7}
clone=$1
make_clone "$clone" "" 1
use_clone "$clone"
for v in $SPEEDS; do
  [ -f ".checkpoints/teacher_${v}ms/state.json" ] && continue
  # main's own fingerprint: resumed as it is
  committed_checkpoint 91da18a "reports/exploration/fixed_std/retraining/checkpoints/teacher_${v}ms" ".checkpoints/teacher_${v}ms"
done
teachers_from_probes "$here" none
if [ "${2:-}" = students ]; then students "$here"; fi
