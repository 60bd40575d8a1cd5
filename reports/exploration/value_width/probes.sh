#!/usr/bin/env bash
# The three value-width probes of README.md: teacher@v as params.yaml has it, the critic [128, 128]
# instead of [256, 256], first 20 M decisions, side by side on 1 torch thread each (resumable:
# rerun to continue from each probe's checkpoint).
#
#     bash reports/exploration/value_width/probes.sh
set -euo pipefail
main=$(cd "$(dirname "$0")/../../.." && pwd)
cd "$main"  # teacher_probe.py reads params.yaml from the repository root
source reports/exploration/lib.sh
probes reports/exploration/value_width/probes_20M vf128 value_arch=128,128
