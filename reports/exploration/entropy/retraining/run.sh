#!/usr/bin/env bash
# The ent_coef 0.01 teachers continued from their 20 M probes (../probes_20M/) to the teacher
# stage's 100 M decisions, in a clone of main with ../ent_coef_teacher.patch applied
# (`teacher.ent_coef: 0.01`) and `threads: 1`, the three speeds side by side; each finished
# teacher scored (evaluation forests, seeds 1001 and 1002) into scores/ and copied into teachers/;
# then their students (DAgger from each and the shipped pre-trained student, side by side), scored
# the same way. Run again with the same clone to resume. `save` copies the clone's resumable teacher
# checkpoints into checkpoints/ (commit them before a session ends); a new clone resumes from
# there, else from the probes' checkpoints. A teacher in teachers/ is not trained again, a student
# scored already is skipped; DAgger checkpoints (385 MB each) stay in the clone.
# Usage: bash reports/exploration/entropy/retraining/run.sh CLONE [save]
#    or: SPEEDS=5 THREADS=2 bash reports/exploration/entropy/retraining/run.sh CLONE  (one speed
#        alone on 2 threads; THREADS counts only when the clone is made)
set -euo pipefail
main=$(cd "$(dirname "$0")/../../../.." && pwd)
here=$main/reports/exploration/entropy/retraining
source "$main/reports/exploration/lib.sh"
continue_probes "$here" "$here/../ent_coef_teacher.patch" "$here/../probes_20M/ent01" "$@"
