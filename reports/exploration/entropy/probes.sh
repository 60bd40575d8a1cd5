#!/usr/bin/env bash
# The three entropy probes of README.md: teacher@v as params.yaml has it with an entropy bonus,
# ent_coef 0.01 instead of Table I's 0.0, first 20 M decisions, side by side on 1 torch thread
# each (resumable: rerun to continue from each probe's checkpoint).
#
#     bash reports/exploration/entropy/probes.sh
set -euo pipefail
main=$(cd "$(dirname "$0")/../../.." && pwd)
cd "$main"  # teacher_probe.py reads params.yaml from the repository root
source reports/exploration/lib.sh
probes reports/exploration/entropy/probes_20M ent01 ent_coef=0.01
