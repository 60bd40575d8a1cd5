"""The probes' table: evaluation score, failures, training success per 4 M decisions, wall time.

    python reports/exploration/obstacles_observed/compare.py

Six cylinders with seed 0 is ``../ppo_epochs/epochs3_20M/`` (``*_ep3lrs_7``): the same command
without ``n_obstacles_observed``, on the same kind of machine (session 20).
"""

import json
from pathlib import Path

import pandas as pd

here = Path(__file__).parent
baseline = here.parent / "ppo_epochs" / "epochs3_20M"
runs = {"6 cylinders, seed 0": (baseline, "ep3lrs_7"), "6 cylinders, seed 1": (here, "k6_seed1"),
        "10 cylinders, seed 0": (here, "k10_seed0"), "10 cylinders, seed 1": (here, "k10_seed1")}
print("| teacher@7, 20 M decisions | evaluation success (500 drones, 95 % CI) | mean v_x | "
      "failures cylinder / drone / map | training success 0–4 / 4–8 / 8–12 / 12–16 / 16–20 M | "
      "wall time |")
print("|---|---|---|---|---|---|")
for name, (folder, tag) in runs.items():
    m = json.loads((folder / f"eval_{tag}.json").read_text())
    record = json.loads((folder / f"record_{tag}.json").read_text())
    curve = pd.read_csv(folder / f"curve_{tag}.csv")
    band = (curve.interactions - 1) // 4_000_000
    # Training success per band, weighted by the episodes that ended in each rollout.
    bands = (curve.success_rate * curve.episodes).groupby(band).sum() / curve.episodes.groupby(band).sum()
    lo, hi = m["success_ci95"]
    f = m["failures"]
    print(f"| {name} | {100 * m['success_rate']:.1f} % ({100 * lo:.1f}–{100 * hi:.1f}) | "
          f"{m['mean_vx']:.2f} m/s | {f['cylinder']} / {f['drone']} / {f['out_of_map']} | "
          + " / ".join(f"{100 * b:.1f}" for b in bands) + f" % | {record['wall_time_s']:,.0f} s |")
