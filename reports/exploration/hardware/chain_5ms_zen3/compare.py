"""Compare a rerun of the 5 m/s chain (one_speed_chain.sh in a fresh clone) with the Zen 2 chain.

Both ran the same code and params (main's src, params.yaml and dvc.yaml are unchanged between
9a94337 and the rerun's commit) on 2 threads. Prints, stage by stage, whether every curve row but
the wall time is identical, whether the shipped weights are identical, the evaluation metrics of
both, and each stage's wall time from its record.
Usage: python compare.py RERUN_CLONE [ZEN2_CHAIN_DIR]
"""
import csv
import json
import sys
from pathlib import Path

import torch

rerun = Path(sys.argv[1])
zen2 = Path(sys.argv[2]) if len(sys.argv) > 2 else Path(__file__).parent.parent / "chain_5ms"


def curve_identical(ours: Path, theirs: Path) -> str:
    a, b = list(csv.DictReader(open(ours))), list(csv.DictReader(open(theirs)))
    columns = [c for c in b[0] if c != "wall_time_s"]
    differ = [i for i, (r, s) in enumerate(zip(a, b)) if any(r[c] != s[c] for c in columns)]
    first = (f"first differing row {differ[0] + 1} ({a[differ[0]][columns[0]]} {columns[0]})"
             if differ else "none differs")
    return (f"{len(a)} rows against {len(b)}, every column but wall_time_s identical: "
            f"{not differ and len(a) == len(b)}; {first}")


def weights_identical(ours: Path, theirs: Path) -> bool:
    a, b = torch.load(ours), torch.load(theirs)  # policy.pt is the net's state dict
    return a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)


print("teacher curve:", curve_identical(rerun / "reports/curves/teacher_5ms.csv",
                                        zen2 / "teacher_5ms_curve.csv"))
print("teacher weights identical:", weights_identical(
    rerun / "data/models/teacher_5ms/policy.pt", zen2 / "models/teacher_5ms/policy.pt"))
print("DAgger curve:", curve_identical(rerun / "reports/curves/dagger_5ms.csv",
                                       zen2 / "dagger_5ms_curve.csv"))
for policy in ("teacher", "student"):
    ours = json.load(open(rerun / f"reports/eval/{policy}_5ms.json"))
    theirs = json.load(open(zen2 / f"eval/{policy}_5ms.json"))
    keys = ("success_rate", "mean_vx", "max_vx", "failures")
    print(f"{policy} evaluation:", {k: ours.get(k) for k in keys}, "Zen 2:",
          {k: theirs.get(k) for k in keys}, "identical but the policy path:",
          {k: v for k, v in ours.items() if k != "policy"}
          == {k: v for k, v in theirs.items() if k != "policy"})
print("stage, wall time [s] here, Zen 2 record [s]")
for stage in ("teacher", "student_pretrain", "dagger"):
    ours = json.load(open(rerun / f"reports/training/{stage}_5ms.json"))
    theirs = json.load(open(zen2 / f"training/{stage}_5ms.json"))
    print(f"{stage}, {ours['wall_time_s']}, {theirs['wall_time_s']}")
