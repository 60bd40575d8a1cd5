"""How good is DAgger's "best on validation" choice? Validation against fresh-forest success of
every validated iteration, the students different rules would keep, and the weight averages.

    python reports/exploration/dagger_selection/analyse.py reports/exploration/dagger_selection/5ms

Reads FOLDER/curve.csv (the run's validation scores), FOLDER/scores/iter_<i>_seed<s>.json and
FOLDER/scores/avg_<first>-<last>_seed<s>.json; writes FOLDER/validation_vs_fresh.png. With
``--rules`` it only prints the iterations the rules keep (``run.sh`` scores them).
"""

import json
import re
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

folder = Path(sys.argv[1])
curve = pd.read_csv(folder / "curve.csv").dropna(subset=["validation_success_rate"])
validation = dict(zip(curve.iteration, curve.validation_success_rate))
iterations = sorted(validation)
v = np.array([validation[i] for i in iterations])
smoothed = pd.Series(v, index=iterations).rolling(3, center=True, min_periods=3).mean()
earliest, latest = int(np.argmax(v)), len(v) - 1 - int(np.argmax(v[::-1]))
rules = {"best validation, earliest tie (the stage until session 26)": iterations[earliest],
         "best validation, latest tie (the stage since)": iterations[latest],
         "best 3-validation mean (centre)": int(smoothed.idxmax()),
         "last iteration (300)": iterations[-1]}
if "--rules" in sys.argv:
    print(*sorted(set(rules.values())))
    sys.exit()
scores: dict[str, dict[int | str, float]] = {}
for path in sorted((folder / "scores").glob("*.json")):
    name, seed = re.fullmatch(r"(.+)_seed(\d+)\.json", path.name).groups()
    key = int(name[5:]) if name.startswith("iter_") else name
    scores.setdefault(seed, {})[key] = json.loads(path.read_text())["success_rate"]
fresh = scores["1001"]
f = np.array([fresh.get(i, np.nan) for i in iterations])
ok = ~np.isnan(f)
print(f"{ok.sum()} validated iterations scored on seed 1001: fresh success {100 * np.nanmin(f):.1f}"
      f"-{100 * np.nanmax(f):.1f} %, mean {100 * np.nanmean(f):.1f}; correlation with validation "
      f"{np.corrcoef(v[ok], f[ok])[0, 1]:.2f}")
late = np.array(iterations) >= 150
print(f"iterations >= 150: fresh {100 * np.nanmin(f[late]):.1f}-{100 * np.nanmax(f[late]):.1f} %, "
      f"mean {100 * np.nanmean(f[late]):.1f}; correlation {np.corrcoef(v[ok & late], f[ok & late])[0, 1]:.2f}")

print("| rule | kept iteration | validation | seed 1001 | seed 1002 |")
print("|---|---|---|---|---|")
for rule, i in rules.items():
    print(f"| {rule} | {i} | {validation[i]:.2f} | {100 * fresh.get(i, np.nan):.1f} % | "
          f"{100 * scores.get('1002', {}).get(i, np.nan):.1f} % |")
for name in sorted(k for k in fresh if isinstance(k, str)):
    print(f"| weight average of snapshots {name[4:]} | | | {100 * fresh[name]:.1f} % | "
          f"{100 * scores.get('1002', {}).get(name, np.nan):.1f} % |")

fig, ax = plt.subplots(figsize=(11, 4))
ax.plot(iterations, 100 * v, "o-", label="validation (20 forests, 100 drones)")
ax.plot(np.array(iterations)[ok], 100 * f[ok], "s-", label="fresh forests, seed 1001 (500 drones)")
averages = sorted(k for k in fresh if isinstance(k, str))
for name, style in zip(averages, ["--", ":", "-."]):
    first, last = map(int, name[4:].split("-"))
    ax.hlines(100 * fresh[name], first, last, colors="k", linestyles=style,
              label=f"weight average of the snapshots {first}-{last}, seed 1001")
ax.set_xlabel("DAgger iteration")
ax.set_ylabel("success rate [%]")
ax.set_title(f"dagger@{folder.name.removesuffix('ms')}: validation and fresh-forest success of "
             "each validated student")
ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1), fontsize=7)
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(folder / "validation_vs_fresh.png", dpi=120)
