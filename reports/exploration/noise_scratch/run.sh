#!/usr/bin/env bash
# Main's teacher recipe with the held log std at -1.0 instead of -1.5 from the first decision
# (sigma 0.37 instead of 0.22 of the 15 m/s^2 limit; log_std_scratch.patch), trained to 100 M in a
# clone of main with THREADS (default 2) torch threads, SPEEDS (default 5) side by side; each teacher
# scored (evaluation forests, seeds 1001 and 1002) into scores/ and copied into teachers/, then its
# student (DAgger from it and the shipped pre-trained student), scored the same way. SEED (default
# main's 0) sets params.yaml's top-level seed: another draw, kept in seed<SEED>/ instead of here.
# Run again with the same clone to resume; `save` copies the clone's checkpoints into checkpoints/
# (stop the run first), from which a new clone resumes.
# Usage: [SPEEDS="5 7" THREADS=1 SEED=1] bash reports/exploration/noise_scratch/run.sh CLONE [save]
set -euo pipefail
main=$(cd "$(dirname "$0")/../../.." && pwd)
here=$main/reports/exploration/noise_scratch${SEED:+/seed$SEED}
source "$main/reports/exploration/lib.sh"
export SPEEDS=${SPEEDS:-5}
THREADS=${THREADS:-2} continue_probes "$here" "$main/reports/exploration/noise_scratch/log_std_scratch.patch" \
  scratch "$1" "${2:-}"
