"""Training success of the ReLU teachers against the shipped Tanh teachers' own curves, per 4 M
decisions: the share of drone episodes that ended at the goal, pooled over each bin's rollouts.

Usage: python reports/exploration/activation/compare_curves.py [DIR]
  DIR holds the finished runs' curve_teacher_<v>ms.csv or a run's checkpoints teacher_<v>ms/state.json
  (default: retraining/scores/, else retraining/checkpoints/).
"""

import csv
import json
import sys
from pathlib import Path

HERE = Path(__file__).parent
ROOT = HERE.parents[2]
BIN = 4_000_000


def rows(path: Path) -> list[dict]:
    """The curve's rows (interactions, episodes, success_rate, ...) as floats."""
    if path.suffix == ".json":
        return json.loads(path.read_text())["curve"]
    with path.open() as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def binned(curve: list[dict]) -> dict[int, float]:
    """Success per BIN decisions, each rollout weighted by the episodes it ended."""
    ended, reached = {}, {}
    for row in curve:
        b = int((row["interactions"] - 1) // BIN)
        ended[b] = ended.get(b, 0) + row["episodes"]
        reached[b] = reached.get(b, 0) + row["episodes"] * row["success_rate"]
    return {b: reached[b] / ended[b] for b in ended if ended[b]}


def relu_curve(v: int, dirs: list[Path]) -> Path:
    """The first curve of the ReLU teacher at ``v`` m/s found in ``dirs``."""
    for d in dirs:
        for path in (d / f"curve_teacher_{v}ms.csv", d / f"teacher_{v}ms" / "state.json"):
            if path.exists():
                return path
    raise FileNotFoundError(f"no curve of the {v} m/s ReLU teacher in {[str(d) for d in dirs]}")


def main() -> None:
    default = [HERE / "retraining" / "scores", HERE / "retraining" / "checkpoints"]
    dirs = [Path(sys.argv[1])] if len(sys.argv) > 1 else default
    for v in (3, 5, 7):
        relu = relu_curve(v, dirs)
        ours = binned(rows(relu))
        shipped = binned(rows(ROOT / "reports" / "curves" / f"teacher_{v}ms.csv"))
        print(f"{v} m/s ({relu})")
        print("  decisions    ReLU   Tanh")
        for b in sorted(ours):
            print(f"  {b * 4:3d}-{b * 4 + 4:3d} M  {100 * ours[b]:5.1f}  {100 * shipped.get(b, float('nan')):5.1f}")


if __name__ == "__main__":
    main()
