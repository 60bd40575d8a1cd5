#!/usr/bin/env bash
# Condition 2 of the rule for adopting this recipe at 5 m/s only (README.md): main's code at commit
# BEFORE and the same with by_speed.patch applied (AFTER) write the same forests (params.yaml's), and train the tiny
# configuration's 3 and 7 m/s teachers, the 3 m/s student pre-training and its DAgger to equal
# weights and normalisation; AFTER's 5 m/s teacher, whose settings come from params-tiny.yaml's
# teacher.by_speed, equals BEFORE with this folder's patch and those settings given to every speed.
# Prints one line per output.
# Usage: bash reports/exploration/mirror/narrow_noise/by_speed_check.sh BEFORE
set -euo pipefail
main=$(cd "$(dirname "$0")/../../../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
train() {  # train DIR [full] STAGE@SPEED...: with `full`, keep params.yaml's forests in full_forests/
  local dir=$1 item
  shift
  (cd "$dir" && export PYTHONPATH=$dir/src
   if [ "$1" = full ]; then
     "$main/.venv/bin/replicate" forests > /dev/null
     cp -r data/forests full_forests
     shift
   fi
   "$main/.venv/bin/replicate" --params params-tiny.yaml forests > /dev/null
   for item in "$@"; do
     "$main/.venv/bin/replicate" --params params-tiny.yaml "${item%@*}" --speed "${item#*@}" > /dev/null 2>&1
   done)
}
for side in before after patched; do git clone -q "$main" "$work/$side"; done
git -C "$work/before" checkout -q "$1"
git -C "$work/after" checkout -q "$1"
git -C "$work/after" apply "$main/reports/exploration/mirror/narrow_noise/by_speed.patch"
git -C "$work/patched" checkout -q "$1"
git -C "$work/patched" apply "$main/reports/exploration/mirror/narrow_noise/narrow_noise_teacher.patch"
# the patch's settings for every speed = AFTER's params-tiny.yaml teacher.by_speed.5
sed -i 's/^  net_arch: \[32, 32\]$/  net_arch: [24, 24]\n  log_std_init: -1.0\n  symmetric: true/' "$work/patched/params-tiny.yaml"
train "$work/before" full teacher@3 teacher@7 student-pretrain@3 dagger@3
train "$work/after" full teacher@3 teacher@5 teacher@7 student-pretrain@3 dagger@3
train "$work/patched" teacher@5
"$main/.venv/bin/python" - "$work" <<'PY'
import sys
from pathlib import Path

import numpy as np
import torch

work = Path(sys.argv[1])
for split in ("train", "validation", "evaluation"):
    with np.load(work / "before" / "full_forests" / f"{split}.npz") as a, \
            np.load(work / "after" / "full_forests" / f"{split}.npz") as b:
        same = a.files == b.files and all(np.array_equal(a[k], b[k]) for k in a.files)
    print(f"forests {split}: after against before: {'equal' if same else 'DIFFER'}")
pairs = [("before", "teacher_3ms"), ("before", "teacher_7ms"), ("before", "student_pretrain_3ms"),
         ("before", "student_3ms"), ("patched", "teacher_5ms")]
for side, name in pairs:
    a, b = (work / s / "data" / "models" / name for s in (side, "after"))
    wa, wb = torch.load(a / "policy.pt"), torch.load(b / "policy.pt")
    weights = wa.keys() == wb.keys() and all(torch.equal(wa[k], wb[k]) for k in wa)
    with np.load(a / "normalization.npz") as na, np.load(b / "normalization.npz") as nb:
        normalization = all(np.array_equal(na[k], nb[k]) for k in na.files)
    # the tiny widths show these are the runs above, not the shipped policies the clones hold
    widths = [tuple(v.shape)[0] for k, v in wb.items() if k.endswith("weight")][:-1]
    print(f"{name} (widths {widths}): after against {side}: weights {'equal' if weights else 'DIFFER'}, "
          f"normalisation {'equal' if normalization else 'DIFFERS'}")
PY
