"""Evaluation success of the [128, 128] teachers against decisions and against wall time, beside
the shipped [256, 256] run's (its first 20 M in ``../ppo_epochs/epochs3_20M/``, its checkpoints in
``../ppo_epochs/retraining/scores/``, its 100 M policies' wall times in ``reports/training/``) and
beside that run's 32 M checkpoints (7 m/s: 46 M) annealed over 20 M more (``../short_budget/``).
Both ran three side by side on 1 torch thread each on the 2-core AVX2-only EPYC.

    python reports/exploration/net_width_128/success_vs_time.py
"""

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = Path(__file__).parent
EPOCHS = HERE.parent / "ppo_epochs"
SHORT = HERE.parent / "short_budget" / "scores"
RECORDS = HERE.parents[2] / "reports" / "training"


def load(path: Path) -> dict:
    return json.loads(path.read_text())


def points(scores: list[Path], final: Path | None, record: dict | None) -> list[tuple]:
    """(decisions [M], wall time [h], success [%]) of checkpoint scores and the final policy."""
    rows = [(d["interactions"] / 1e6, d["wall_time_s"] / 3600, 100 * d["success_rate"])
            for d in map(load, scores)]
    if final is not None and final.exists() and record is not None:
        rows.append((record["interactions"] / 1e6, record["wall_time_s"] / 3600,
                     100 * load(final)["success_rate"]))
    return sorted(rows)


fig, axes = plt.subplots(2, 3, figsize=(11, 6.2), sharey=True)
for column, v in enumerate((3, 5, 7)):
    first = load(EPOCHS / f"epochs3_20M/record_ep3lrs_{v}.json")
    shipped = points(list((EPOCHS / "retraining/scores").glob(f"teacher_{v}ms_*.*M.json")),
                     EPOCHS / f"retraining/scores/teacher_{v}ms_100M.json", load(RECORDS / f"teacher_{v}ms.json"))
    shipped.insert(0, (20.0, first["wall_time_s"] / 3600,
                       100 * load(EPOCHS / f"epochs3_20M/eval_ep3lrs_{v}.json")["success_rate"]))
    budget = 66 if v == 7 else 52
    short = points([], SHORT / f"teacher_{v}ms_{budget}M.json",
                   load(SHORT / f"record_teacher_{v}ms_{budget}M.json"))
    record = HERE / f"scores/record_teacher_{v}ms.json"
    marks = [HERE / f"scores/teacher_{v}ms_{m}M.json" for m in (20, 40, 50, 65, 80)]
    narrow = points([p for p in marks if p.exists()],
                    HERE / f"scores/teacher_{v}ms_100M.json", load(record) if record.exists() else None)
    for row, (x, label) in enumerate(((0, "decisions [M]"), (1, "wall time, three side by side [h]"))):
        ax = axes[row, column]
        ax.plot([p[x] for p in shipped], [p[2] for p in shipped], "D-", label="[256, 256] (shipped)")
        ax.plot([p[x] for p in short], [p[2] for p in short], "s", label="[256, 256], 52 M (7 m/s: 66 M)")
        ax.plot([p[x] for p in narrow], [p[2] for p in narrow], "o-", label="[128, 128]")
        ax.set(xlabel=label, title=f"teacher {v} m/s")
        ax.grid(alpha=0.3)
    axes[0, column].set_xlim(0, 105)
for ax in axes[:, 0]:
    ax.set_ylabel("evaluation success [%]")
axes[0, 0].legend(fontsize=8, loc="lower right")
fig.tight_layout()
fig.savefig(HERE / "success_vs_time.png", dpi=120)
