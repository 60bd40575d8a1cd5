#!/usr/bin/env bash
# Main's teacher recipe with a one-pass mirror-equivariant actor, mu(M o) = M mu(o)
# (one_pass_teacher.patch: teacher.symmetric true, 100 M decisions as main's), trained in a clone of
# main with THREADS (default 2) torch threads, SPEEDS (default 5) side by side; each teacher scored
# (evaluation forests, seeds 1001 and 1002) into scores/ and copied into teachers/, then its student
# (DAgger from it and the shipped pre-trained student), scored the same way. Run again with the same
# clone to resume; `save` copies the clone's checkpoints into checkpoints/ (stop the run first), from
# which a new clone resumes.
# Usage: [SPEEDS="5 7" THREADS=1] bash reports/exploration/mirror/one_pass/run.sh CLONE [save]
set -euo pipefail
main=$(cd "$(dirname "$0")/../../../.." && pwd)
here=$main/reports/exploration/mirror/one_pass
source "$main/reports/exploration/lib.sh"
export SPEEDS=${SPEEDS:-5}
THREADS=${THREADS:-2} continue_probes "$here" "$here/one_pass_teacher.patch" scratch "$1" "${2:-}"
