#!/usr/bin/env bash
# DAgger with beta = 0.95 instead of params.yaml's 0.99 (`dvc exp run -S beta=0.95`) from main's
# shipped 3 and 7 m/s teachers (SPEEDS, default "3 7") and pre-trained students, in a clone of main,
# side by side on 1 torch thread each; each student scored over the 300 forests (evaluation forests,
# seeds 1001 and 1002) into scores/. Run again with the same clone to resume.
# Usage: [SPEEDS="3 7"] bash reports/exploration/beta_095/run.sh CLONE
set -euo pipefail
main=$(cd "$(dirname "$0")/../../.." && pwd)
source "$main/reports/exploration/lib.sh"
edited_clone "$1" "" 's/^beta: 0.99 /beta: 0.95 /' '^beta: 0.95 '
SPEEDS=${SPEEDS:-3 7} students "$main/reports/exploration/beta_095"
