#!/usr/bin/env bash
# The fixed-noise teachers continued from their 20 M probes (../probes_20M/) to the teacher
# stage's 100 M decisions, in a clone of main with ../log_std_fixed_teacher.patch applied
# (`teacher.log_std_fixed: true`) and `threads: 1`, the three speeds side by side; each finished
# teacher scored (evaluation forests, seeds 1001 and 1002) into scores/ and copied into teachers/;
# then their students (DAgger from each and the shipped pre-trained student, side by side), scored
# the same way. Run again with the same clone to resume. `save` copies the clone's resumable teacher
# checkpoints into checkpoints/ (commit them before a session ends); a new clone resumes from
# there, else from the probes' checkpoints.
# Usage: bash reports/exploration/fixed_std/retraining/run.sh CLONE [save]
set -euo pipefail
main=$(cd "$(dirname "$0")/../../../.." && pwd)
here=$main/reports/exploration/fixed_std/retraining
source "$main/reports/exploration/lib.sh"
continue_probes "$here" "$here/../log_std_fixed_teacher.patch" "$here/../probes_20M/fixed" "$@"
