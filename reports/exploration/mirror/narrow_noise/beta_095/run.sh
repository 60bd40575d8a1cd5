#!/usr/bin/env bash
# DAgger with beta = 0.95 instead of params.yaml's 0.99 (the paper's Alg. 1 coefficient; the
# pipeline's `dvc exp run -S beta=0.95` ablation) from the mirror -1.0 5 m/s teacher of draw SEED
# (default main's 0: ../teachers/, SEED=1: ../seed1/teachers/) and main's shipped pre-trained
# student, in a clone of main with ../narrow_noise_teacher.patch (to load the mirror teacher) on 1
# torch thread; the student scored over the 300 forests (evaluation forests, seeds 1001 and 1002)
# into scores/ (seed<SEED>/scores/). Run again with the same clone to resume.
# Usage: [SEED=1] bash reports/exploration/mirror/narrow_noise/beta_095/run.sh CLONE
set -euo pipefail
main=$(cd "$(dirname "$0")/../../../../.." && pwd)
probe=$main/reports/exploration/mirror/narrow_noise
here=$probe/beta_095${SEED:+/seed$SEED}
source "$main/reports/exploration/lib.sh"
student_from_teacher "$1" "$probe/narrow_noise_teacher.patch" \
  "$probe${SEED:+/seed$SEED}/teachers/teacher_5ms" "$here" 's/^beta: 0.99 /beta: 0.95 /' '^beta: 0.95 '
