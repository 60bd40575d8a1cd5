"""Training success of the teacher with gamma 0.99 against 0.951 per decision, pooled per 2 M.

    python reports/exploration/discount/compare.py        # from the repository root

Reads the previous teachers' curves (gamma_0.99/) and the pipeline's (reports/curves/).
"""

from pathlib import Path

import pandas as pd

HERE = Path(__file__).parent
WINDOW = 2_000_000


def pooled(curve: pd.DataFrame) -> pd.DataFrame:
    """Episode-weighted success, cylinder share and mean v_x per 2 M-decision window."""
    window = (curve.interactions - 1) // WINDOW
    weighted = curve[["success_rate", "cylinder_rate", "mean_vx"]].mul(curve.episodes, axis=0)
    sums = weighted.groupby(window).sum()
    return sums.div(curve.episodes.groupby(window).sum(), axis=0)


for speed in (3, 5, 7):
    old = pooled(pd.read_csv(HERE / "gamma_0.99" / f"teacher_{speed}ms.csv"))
    new = pooled(pd.read_csv(f"reports/curves/teacher_{speed}ms.csv"))
    print(f"\n{speed} m/s  decisions | success 0.99 / 0.951 | cylinder 0.99 / 0.951 | v_x 0.99 / 0.951")
    for k in new.index:
        o, n = old.loc[k], new.loc[k]
        print(f"  {2 * k:2d}-{2 * k + 2:2d} M | {100 * o.success_rate:5.1f} / {100 * n.success_rate:5.1f} %"
              f" | {100 * o.cylinder_rate:5.1f} / {100 * n.cylinder_rate:5.1f} %"
              f" | {o.mean_vx:.2f} / {n.mean_vx:.2f}")
