#!/usr/bin/env bash
# The ReLU teachers continued from their 20 M probes (../probes_20M/) to the teacher stage's 100 M
# decisions: a clone of main with ../relu_teacher.patch applied (`teacher.activation: relu`),
# `threads: 1`, the three speeds side by side; then each finished teacher scored on the evaluation
# forests and on fresh ones (seeds 1001, 1002) into scores/ and copied into teachers/ (commit both);
# then the ReLU students (DAgger from each ReLU teacher and the shipped pre-trained student, the three
# side by side on 1 thread each), scored the same way.
# Run again with the same clone to resume. `save` copies the clone's resumable teacher checkpoints
# into checkpoints/ (commit them before a session ends); a new clone resumes from there, else it
# starts from the probes' 20 M checkpoints, handed to the stage by
# ../../ppo_epochs/adopt_probe_checkpoint.py. A speed whose teacher is in teachers/ is not trained
# again, nor a student scored already. DAgger checkpoints (385 MB each) stay in the clone: a DAgger
# cut off with its clone starts again. The steps are ../../lib.sh's.
# Usage: bash reports/exploration/activation/retraining/run.sh CLONE [save]
set -euo pipefail
main=$(cd "$(dirname "$0")/../../../.." && pwd)
here=$main/reports/exploration/activation/retraining
source "$main/reports/exploration/lib.sh"
continue_probes "$here" "$here/../relu_teacher.patch" "$here/../probes_20M/relu" "$@"
