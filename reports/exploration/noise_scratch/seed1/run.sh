#!/usr/bin/env bash
# A second draw of ../run.sh: the 5 m/s teacher held at log_std -1.0 from the first decision, with
# params.yaml's top-level seed 1 instead of 0 (log_std_scratch_seed1.patch), alone on THREADS
# (default 2) torch threads, then its student; scores/, teachers/ and checkpoints/ here. Run again
# with the same clone to resume; `save` copies the clone's checkpoints into checkpoints/ (stop the
# run first), from which a new clone resumes.
# Usage: [THREADS=1] bash reports/exploration/noise_scratch/seed1/run.sh CLONE [save]
set -euo pipefail
main=$(cd "$(dirname "$0")/../../../.." && pwd)
here=$main/reports/exploration/noise_scratch/seed1
source "$main/reports/exploration/lib.sh"
export SPEEDS=5
THREADS=${THREADS:-2} continue_probes "$here" "$here/log_std_scratch_seed1.patch" scratch "$1" "${2:-}"
