#!/usr/bin/env bash
# Adopt the fixed-noise teachers into main, only once compare.py and teacher_actions.txt say all
# three conditions of the rule in ../README.md are met: ../log_std_fixed_teacher.patch in full
# (`teacher.log_std_fixed: true`, the PPORun flag, its check and tests); the teachers and students
# run.sh trained in CLONE become the teacher@v and dagger@v outputs, with their records, curves and
# fresh-forest scores; `dvc commit` of those stages and of student_pretrain@v, whose dependency
# ppo.py the patch changes without changing what it trains (its run keeps log_std_fixed false, and
# requires_grad_(True) on a learned log std is a no-op); then `dvc repro` of what follows. The
# scores and curves of the policies it replaces are kept first in shipped_learned_std/.
# Usage: bash reports/exploration/fixed_std/retraining/adopt.sh CLONE
set -euo pipefail
main=$(cd "$(dirname "$0")/../../../.." && pwd)
here=$main/reports/exploration/fixed_std/retraining
source "$main/reports/exploration/lib.sh"
adopt "$here" "$1" shipped_learned_std "student_pretrain@3 student_pretrain@5 student_pretrain@7" \
  "$here/../log_std_fixed_teacher.patch"
