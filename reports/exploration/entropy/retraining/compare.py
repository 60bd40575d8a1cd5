"""The 100 M ent_coef 0.01 teachers and their students against the shipped policies over 300
forests (evaluation forests, seeds 1001 and 1002), the adoption rule of ../README.md, the action
noise the teachers ended with, and training success per 4 M decisions. ``report`` does the same
for another retraining folder (``../../fixed_std/retraining/compare.py``).

    python reports/exploration/entropy/retraining/compare.py     # from the repository root
"""

import json
import sys
from pathlib import Path

HERE = Path(__file__).parent
sys.path.insert(0, str(HERE.parent))
sys.path.insert(0, str(HERE.parents[1] / "activation"))
from compare import log_std  # noqa: E402  (../compare.py)
from compare_curves import ROOT, binned, read_curve, shipped_curve  # noqa: E402

FAILURES = ("cylinder", "drone", "out_of_map", "time_out")
RULE = {"teacher": +2.0, "student": -2.0}  # average over the speeds against the shipped, points


def pooled(paths: list[Path]) -> dict:
    """Success rate [%] and failure counts pooled over the runs in ``paths``."""
    runs = [json.loads(p.read_text()) for p in paths]
    drones = sum(r["n_drones"] for r in runs)
    return {"success": 100 * sum(r["successes"] for r in runs) / drones,
            "failures": {k: sum(r["failures"][k] for r in runs) for k in FAILURES},
            "mean_vx": runs[0]["mean_vx"]}


def ours(here: Path, policy: str, v: int) -> dict:
    name = f"{policy}_{v}ms"
    return pooled([here / "scores" / f"{name}{s}.json" for s in ("", "_seed1001", "_seed1002")])


def shipped(policy: str, v: int) -> dict:
    name = f"{policy}_{v}ms"
    return pooled([ROOT / "reports" / "eval" / f"{name}.json",
                   *(ROOT / "reports" / "generalization" / f"{name}_seed{s}.json" for s in (1001, 1002))])


def report(here: Path, label: str) -> None:
    """Print the comparison for the retraining folder ``here`` (its scores/ and checkpoints/),
    its policies named ``label``."""
    print("\n# 100 M decisions, 300 forests (1,500 drones) per policy")
    for policy in ("teacher", "student"):
        gains = []
        for v in (3, 5, 7):
            if not (here / "scores" / f"{policy}_{v}ms_seed1002.json").exists():
                print(f"{policy} {v} m/s: not scored yet")
                continue
            a, b = ours(here, policy, v), shipped(policy, v)
            gains.append(a["success"] - b["success"])
            print(f"{policy} {v} m/s: {label} {a['success']:.2f} % against shipped {b['success']:.2f} % "
                  f"({gains[-1]:+.2f}); mean v_x on the evaluation forests {a['mean_vx']:.2f} against {b['mean_vx']:.2f}")
            for name, run in ((label, a), ("shipped", b)):
                print(f"  failures cylinder / drone / map / time-out, {name}: "
                      + " / ".join(str(run["failures"][k]) for k in FAILURES))
        if len(gains) == 3:
            average = sum(gains) / 3
            print(f"{policy}s: {average:+.2f} points on average; the rule asks for {RULE[policy]:+.1f}: "
                  f"{'met' if average >= RULE[policy] else 'NOT met'}")

    print("\n# the teachers at 100 M")
    for v in (3, 5, 7):
        model = here / "checkpoints" / f"teacher_{v}ms" / "model.zip"  # the last, saved by `run.sh CLONE save`
        if model.exists():
            print(f"{v} m/s: log_std (x, y, z) {log_std(model)}")
        curve_path = here / "scores" / f"curve_teacher_{v}ms.csv"
        if not curve_path.exists():
            continue
        mine = binned(read_curve(curve_path))
        base = binned(shipped_curve(v))
        print(f"  training success [%]  decisions  {label}  shipped")
        for b in mine.index:
            print(f"  {b * 4:28d}-{b * 4 + 4:3d} M  {100 * mine[b]:{len(label)}.1f}  {100 * base[b]:7.1f}")


if __name__ == "__main__":
    report(HERE, "ent_coef 0.01")
