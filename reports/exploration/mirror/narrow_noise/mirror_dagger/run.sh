#!/usr/bin/env bash
# DAgger with mirrored minibatches (`dagger.mirror: true`; mirror_dagger.patch is
# ../narrow_noise_teacher.patch plus the mirrored fit) from the mirror -1.0 5 m/s teacher of draw SEED
# (default main's 0: ../teachers/, SEED=1: ../seed1/teachers/) and main's shipped pre-trained student,
# in a clone of main on 1 torch thread; the student scored over the 300 forests (evaluation forests,
# seeds 1001 and 1002) into scores/ (seed<SEED>/scores/). Run again with the same clone to resume.
# Usage: [SEED=1] bash reports/exploration/mirror/narrow_noise/mirror_dagger/run.sh CLONE
set -euo pipefail
main=$(cd "$(dirname "$0")/../../../../.." && pwd)
probe=$main/reports/exploration/mirror/narrow_noise/mirror_dagger
here=$probe${SEED:+/seed$SEED}
teachers=$probe/..${SEED:+/seed$SEED}/teachers
source "$main/reports/exploration/lib.sh"
student_from_teacher "$1" "$probe/mirror_dagger.patch" "$teachers/teacher_5ms" "$here" \
  's/^  mirror: false  /  mirror: true   /' '^  mirror: true '
