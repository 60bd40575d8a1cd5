#!/usr/bin/env bash
# After the chain: student pre-training and DAgger at 7, then 3 m/s, alone on 2 threads, each by
# `dvc repro --single-item --force` (../../one_speed_chain.sh with STAGES), in the chain's clone DIR,
# whose 3 and 7 m/s teachers are the shipped ones; each stage's wall time goes to DIR/chain_<v>ms.log.
# (The committed others.log was written by this script's first form, commit ef58f4a, which ran the
# same stages by the same commands in its own copy of the chain's loop.) The students were then
# scored on the evaluation forests with `replicate evaluate ... --seed 0 --threads 1` (student_<v>ms.json).
# Usage: bash reports/exploration/hardware/chain_5ms_session46/students_3_7ms/run_others.sh DIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
for v in 7 3; do
  STAGES="student_pretrain dagger" bash "$here/../../one_speed_chain.sh" "$v" "$1"
done
