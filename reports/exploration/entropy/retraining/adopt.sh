#!/usr/bin/env bash
# Adopt ent_coef 0.01 into main, once compare.py says both halves of the rule in ../README.md are
# met: `teacher.ent_coef: 0.01` in params.yaml; the teachers and students run.sh trained in CLONE
# become the teacher@v and dagger@v outputs, with their records and curves; `dvc commit` of those
# stages, `dvc repro` of what follows them (evaluation, density, Table II, figures); and the
# fresh-forest scores of reports/generalization/ from scores/, which were flown with the same
# commands as reports/generalization/run.sh. The scores and curves of the policies it replaces are
# kept first in shipped_ent0/. Not run: the students missed the rule (../README.md).
# Usage: bash reports/exploration/entropy/retraining/adopt.sh CLONE
set -euo pipefail
main=$(cd "$(dirname "$0")/../../../.." && pwd)
here=$main/reports/exploration/entropy/retraining
source "$main/reports/exploration/lib.sh"
adopt "$here" "$1" shipped_ent0 "" --include=params.yaml "$here/../ent_coef_teacher.patch"
