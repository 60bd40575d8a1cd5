#!/usr/bin/env bash
# The held-noise teachers (main's recipe) continued from their 73 M-decision checkpoints (commit
# 91da18a, fixed_std/retraining/) to 100 M with the held log std raised from -1.5 to LOG_STD
# (default -1.0: sigma 0.37 instead of 0.22 of the 15 m/s^2 limit; log_std_raise.patch, then the
# clone's teacher.log_std_init set to LOG_STD), in a clone of main with `threads: 1`, SPEEDS
# (default "5 7") side by side; each teacher scored (evaluation forests, seeds 1001 and 1002) into
# scores/ and copied into teachers/, then their students (DAgger from each and the shipped
# pre-trained student), scored the same way. With LOG_STD -1.0 the folder is this one, else
# log_std_<LOG_STD>/ inside it. The control is ../noise_anneal/control/: main's recipe continued
# from the same checkpoints on a Zen 3 like this one. STAGES=teachers stops before the students;
# THREADS (default 1) sets a new clone's torch threads.
# Run again with the same clone to resume; `save` copies the clone's checkpoints into
# checkpoints/, from which a new clone resumes.
# Usage: [LOG_STD=-0.5] bash reports/exploration/noise_raise/run.sh CLONE [save]
set -euo pipefail
main=$(cd "$(dirname "$0")/../../.." && pwd)
log_std=${LOG_STD:--1.0}
here=$main/reports/exploration/noise_raise
[ "$log_std" = -1.0 ] || here=$here/log_std_$log_std
mkdir -p "$here"
source "$main/reports/exploration/lib.sh"
export SPEEDS=${SPEEDS:-5 7}
clone=$1
if [ "${2:-}" = save ]; then
  save_checkpoints "$clone" "$here"
  exit
fi
if [ ! -d "$clone" ]; then
  make_clone "$clone" "$main/reports/exploration/noise_raise/log_std_raise.patch" "${THREADS:-1}"
  sed -i "s/^  log_std_init: -1.0 /  log_std_init: $log_std /" "$clone/params.yaml"
fi
use_clone "$clone"
for v in $SPEEDS; do
  if [ -f ".checkpoints/teacher_${v}ms/state.json" ] || [ -d "$here/checkpoints/teacher_${v}ms" ] \
      || [ -d "$here/teachers/teacher_${v}ms" ]; then continue; fi
  at73=$(mktemp -d)
  committed_checkpoint 91da18a "reports/exploration/fixed_std/retraining/checkpoints/teacher_${v}ms" "$at73"
  python "$main/reports/exploration/noise_raise/hand_over.py" "$v" "$at73"
  rm -rf "$at73"
done
teachers_from_probes "$here" none
[ "${STAGES:-}" = teachers ] || students "$here"
