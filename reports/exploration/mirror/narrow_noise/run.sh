#!/usr/bin/env bash
# The two narrow mirror passes of ../narrow/ (f a [180, 180] MLP, mean action (f(o) + M f(M o)) / 2,
# main's [256, 256] critic) with the held log std at -1.0 instead of -1.5 from the first decision,
# as ../../noise_scratch/ (narrow_noise_teacher.patch: ../narrow/narrow_teacher.patch plus that
# line), trained to 100 M in a clone of main with THREADS (default 2) torch threads, SPEEDS (default
# 5) side by side; each teacher scored (evaluation forests, seeds 1001 and 1002) into scores/ and
# copied into teachers/, then its student (DAgger from it and the shipped pre-trained student),
# scored the same way. SEED (default main's 0) sets params.yaml's top-level seed: another draw,
# kept in seed<SEED>/ instead of here.
# Run again with the same clone to resume; `save` copies the clone's checkpoints into checkpoints/
# (stop the run first), from which a new clone resumes.
# Usage: [SPEEDS="5 7" THREADS=1 SEED=1] bash reports/exploration/mirror/narrow_noise/run.sh CLONE [save]
set -euo pipefail
main=$(cd "$(dirname "$0")/../../../.." && pwd)
probe=$main/reports/exploration/mirror/narrow_noise
here=$probe${SEED:+/seed$SEED}
source "$main/reports/exploration/lib.sh"
export SPEEDS=${SPEEDS:-5}
THREADS=${THREADS:-2} continue_probes "$here" "$probe/narrow_noise_teacher.patch" scratch "$1" "${2:-}"
