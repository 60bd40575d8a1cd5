"""Which validation predicts a student's flight in fresh forests best?

    python reports/exploration/dagger_validation/predict.py > reports/exploration/dagger_validation/predict.txt

For the 30 validated iterations of dagger@5 and dagger@7 (the same iterates in every run here:
their losses are equal), compares each validation's score with the fresh-forest score
`../dagger_selection/` measured for the same iteration's student (seed 1001, 100 new forests,
500 drones): the shipped 100-drone validation, 500 drones in the 20 forests, 500 drones in 100.
"""

import csv
import json
from pathlib import Path

import numpy as np

HERE = Path(__file__).parent
RUNS = {"100 drones, 20 forests (shipped)": str(HERE / "shipped_before/curve_dagger_{v}ms.csv"),
        "500 drones, 20 forests": str(HERE / "scores/curve_dagger_{v}ms.csv"),
        "500 drones, 100 forests": str(HERE / "scores_100_forests/curve_dagger_{v}ms.csv")}


def validation(path: str) -> dict[int, float]:
    rows = csv.DictReader(open(path))
    return {int(r["iteration"]): float(r["validation_success_rate"]) for r in rows
            if r["validation_success_rate"] != "nan"}


for v in (5, 7):
    fresh_dir = HERE.parent / f"dagger_selection/{v}ms/scores"
    fresh = {i: json.loads((fresh_dir / f"iter_{i:03d}_seed1001.json").read_text())["success_rate"]
             for i in range(10, 301, 10)}
    iterations = sorted(fresh)
    f = np.array([fresh[i] for i in iterations])
    print(f"{v} m/s, 30 validated students; fresh (seed 1001) {100 * f.min():.1f}-{100 * f.max():.1f} %")
    for name, path in RUNS.items():
        val = validation(path.format(v=v))
        x = np.array([val[i] for i in iterations])
        late = np.array(iterations) >= 150
        best = iterations[max(range(len(x)), key=lambda k: (x[k], k))]  # the stage's latest-tie rule
        print(f"  {name}: correlation {np.corrcoef(x, f)[0, 1]:.2f} (from 150 on "
              f"{np.corrcoef(x[late], f[late])[0, 1]:.2f}), mean |validation - fresh| "
              f"{100 * np.mean(np.abs(x - f)):.1f} points; keeps {best}, fresh {100 * fresh[best]:.1f} %")
