#!/usr/bin/env bash
# The three fixed-noise probes of README.md: teacher@v as params.yaml has it with log_std held at
# log_std_init (-1.5) instead of learned, first 20 M decisions, side by side on 1 torch thread each,
# in a clone of main with log_std_fixed.patch applied (resumable: rerun with the same clone).
#
#     bash reports/exploration/fixed_std/probes.sh CLONE
set -euo pipefail
main=$(cd "$(dirname "$0")/../../.." && pwd)
here=$main/reports/exploration/fixed_std
source "$main/reports/exploration/lib.sh"
make_clone "$1" "$here/log_std_fixed.patch"
use_clone "$1"  # teacher_probe.py reads params.yaml from the working directory, src from PYTHONPATH
probes "$here/probes_20M" fixed log_std_fixed=true
