"""Training success of the ReLU teachers against the shipped Tanh teachers' own curves, per 4 M
decisions: the share of drone episodes that ended at the goal, pooled over each bin's rollouts.

Usage: python reports/exploration/activation/compare_curves.py [DIR [SPEED ...]]
  DIR holds the finished runs' curve_teacher_<v>ms.csv or a run's checkpoints teacher_<v>ms/state.json
  (default: retraining/scores/, else retraining/checkpoints/); SPEED: the speeds to compare (3 5 7).
"""

import json
import sys
from pathlib import Path

import pandas as pd

HERE = Path(__file__).parent
ROOT = HERE.parents[2]
BIN = 4_000_000


def read_curve(path: Path) -> pd.DataFrame:
    """A curve CSV, or the curve inside a teacher checkpoint's state.json."""
    if path.suffix == ".json":
        return pd.DataFrame(json.loads(path.read_text())["curve"])
    return pd.read_csv(path)


def binned(curve: pd.DataFrame) -> pd.Series:
    """Success per BIN decisions, each rollout weighted by the episodes it ended
    (as ``pooled`` in ../discount/compare.py)."""
    window = (curve.interactions - 1) // BIN
    goals = (curve.success_rate * curve.episodes).groupby(window).sum()
    return goals / curve.episodes.groupby(window).sum()


def shipped_curve(v: int) -> pd.DataFrame:
    """The training curve of the shipped teacher at ``v`` m/s, which the probes are compared with."""
    return read_curve(ROOT / "reports" / "curves" / f"teacher_{v}ms.csv")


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
    speeds = [int(v) for v in sys.argv[2:]] or [3, 5, 7]
    for v in speeds:
        relu = relu_curve(v, dirs)
        ours = binned(read_curve(relu))
        shipped = binned(shipped_curve(v))
        print(f"{v} m/s ({relu})")
        print("  decisions    ReLU   Tanh")
        for b in ours.index:
            print(f"  {b * 4:3d}-{b * 4 + 4:3d} M  {100 * ours[b]:5.1f}  {100 * shipped.get(b, float('nan')):5.1f}")


if __name__ == "__main__":
    main()
