"""Evaluation success of the teachers against decisions: drones restarting one by one (the shipped
run's checkpoints) and half the swarms restarting together (this run), one panel per speed.

    python reports/exploration/swarm_restart/pipeline_40M/plot.py
"""

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = Path(__file__).parent
ROOT = HERE.parents[3]


def success(path: Path) -> float:
    return 100 * json.loads(path.read_text())["success_rate"]


def checkpoint(path: Path) -> tuple[float, float]:
    """(decisions in millions, success) of an ``evaluate_checkpoint.py`` score."""
    return json.loads(path.read_text())["interactions"] / 1e6, success(path)


net_width = ROOT / "reports/exploration/net_width"
fig, axes = plt.subplots(1, 3, figsize=(11, 3.4), sharey=True)
for ax, v in zip(axes, (3, 5, 7)):
    shipped = sorted(checkpoint(p) for p in net_width.glob(f"teacher_{v}ms_256x256_*M.json"))
    shipped.append((80.0, success(ROOT / f"reports/eval/teacher_{v}ms.json")))
    mixed = [checkpoint(HERE / f"teacher_{v}ms_20M.json"), (40.0, success(HERE / f"teacher_{v}ms_40M.json"))]
    ax.plot(*zip(*shipped), "o-", label="drones restart one by one (shipped)")
    ax.plot(*zip(*mixed), "s-", label="half the swarms restart together")
    ax.set(title=f"teacher {v} m/s", xlabel="decisions [M]", xlim=(0, 85))
    ax.grid(alpha=0.3)
axes[0].set_ylabel("evaluation success [%]")
axes[0].legend(fontsize=8, loc="lower right")
fig.tight_layout()
fig.savefig(HERE / "teacher_success_vs_decisions.png", dpi=120)
