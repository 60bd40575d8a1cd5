"""Training success of the two teacher@7 runs, by decisions and by wall time.

    python reports/exploration/net_width/compare_curves.py

[512, 512]: the 35 M run shipped before this change (``curve_7ms_512x512_35M.csv``, its
``reports/curves/teacher_7ms.csv``); [256, 256]: the 80 M run of ``reports/curves/teacher_7ms.csv``.
Both alone on 2 threads. Success is episode-weighted over each window (80 m course, full density
after the first 10 M decisions).
"""

from pathlib import Path

import pandas as pd

here = Path(__file__).parent
runs = {"[512, 512]": pd.read_csv(here / "curve_7ms_512x512_35M.csv"),
        "[256, 256]": pd.read_csv("reports/curves/teacher_7ms.csv")}


def windowed(curve: pd.DataFrame, column: str, width: float) -> pd.Series:
    """Episode-weighted training success per complete window of ``column``."""
    curve = curve[curve[column] < curve[column].iloc[-1] // width * width]
    window = (curve[column] // width * width).rename(column)
    goals = (curve["success_rate"] * curve["episodes"]).groupby(window).sum()
    return goals / curve["episodes"].groupby(window).sum()


for column, width, unit, scale in [("interactions", 5e6, "M decisions", 1e6),
                                   ("wall_time_s", 600, "min", 60)]:
    table = pd.DataFrame({name: windowed(curve, column, width) for name, curve in runs.items()})
    table.index = [f"{start / scale:g}-{(start + width) / scale:g} {unit}" for start in table.index]
    print(f"training success by {column}:")
    print(table.map(lambda x: "" if pd.isna(x) else f"{x:.1%}").to_string(), "\n")
