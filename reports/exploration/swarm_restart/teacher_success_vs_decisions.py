"""Evaluation success of the teachers against decisions: drones restarting one by one (the run
shipped until the mixed world, its checkpoints), half the swarms restarting together (the run
of 40 M decisions continued to 80 M), and that run continued to 100 M with Adam's step size
annealed linearly to 0 over the last 20 M (``../lr_anneal/``), all with 5 PPO epochs; and the
shipped run, 3 epochs with the step size settling from 1e-3 to 3e-4 over the first 10 M and the
same anneal (``../ppo_epochs/epochs3_20M/``, then ``../ppo_epochs/retraining/``), one panel per
speed.

    python reports/exploration/swarm_restart/teacher_success_vs_decisions.py
"""

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = Path(__file__).parent
NET_WIDTH = HERE.parent / "net_width"
ANNEAL = HERE.parent / "lr_anneal"
EPOCHS = HERE.parent / "ppo_epochs"


def success(path: Path) -> float:
    return 100 * json.loads(path.read_text())["success_rate"]


def checkpoint(path: Path) -> tuple[float, float]:
    """(decisions in millions, success) of an ``evaluate_checkpoint.py`` score."""
    return json.loads(path.read_text())["interactions"] / 1e6, success(path)


fig, axes = plt.subplots(1, 3, figsize=(11, 3.4), sharey=True)
for ax, v in zip(axes, (3, 5, 7)):
    one_by_one = sorted(checkpoint(p) for p in NET_WIDTH.glob(f"teacher_{v}ms_256x256_*M.json"))
    one_by_one.append((80.0, success(HERE / f"one_by_one_80M/teacher_{v}ms.json")))
    mixed = [checkpoint(HERE / f"pipeline_40M/teacher_{v}ms_20M.json"),
             (40.0, success(HERE / f"pipeline_40M/teacher_{v}ms_40M.json")),
             *(checkpoint(HERE / f"pipeline_80M/teacher_{v}ms_{m}M.json") for m in (50, 65)),
             (80.0, success(HERE / f"pipeline_80M/teacher_{v}ms_80M.json"))]
    annealed = [mixed[-1], checkpoint(ANNEAL / f"checkpoints/teacher_{v}ms_90M.json"),
                (100.0, success(ANNEAL / f"annealed_100M/teacher_{v}ms.json"))]
    # The checkpoints' scores carry their decision counts (names like 31.6M); the 100 M score is
    # `replicate evaluate`'s output, which has none, so it is added by name.
    shipped = [(20.0, success(EPOCHS / f"epochs3_20M/eval_ep3lrs_{v}.json")),
               *sorted(checkpoint(p) for p in (EPOCHS / "retraining/scores").glob(f"teacher_{v}ms_*.*M.json")),
               (100.0, success(EPOCHS / f"retraining/scores/teacher_{v}ms_100M.json"))]
    ax.plot(*zip(*one_by_one), "o-", label="drones restart one by one")
    ax.plot(*zip(*mixed), "s-", label="half the swarms restart together")
    ax.plot(*zip(*annealed), "^--", label="... step size annealed to 0 over 80-100 M")
    ax.plot(*zip(*shipped), "D-", label="... 3 epochs, step size settling from 1e-3 (shipped)")
    ax.set(title=f"teacher {v} m/s", xlabel="decisions [M]", xlim=(0, 105))
    ax.grid(alpha=0.3)
axes[0].set_ylabel("evaluation success [%]")
axes[0].legend(fontsize=8, loc="lower right")
fig.tight_layout()
fig.savefig(HERE / "teacher_success_vs_decisions.png", dpi=120)
