"""Training success [%] per 2 M decisions of the mirror tries against main's recipe's three 5 m/s
curves (the shipped teacher, ../hardware/chain_5ms_fixed_seed1/, ../hardware/chain_5ms_session46/).

    python reports/exploration/mirror/curves.py     # from the repository root
"""

from pathlib import Path

import pandas as pd

HERE = Path(__file__).parent
MAIN = {"shipped": HERE.parent.parent / "curves" / "teacher_5ms.csv",
        "fixed_seed1": HERE.parent / "hardware" / "chain_5ms_fixed_seed1" / "teacher_5ms_curve.csv",
        "session46": HERE.parent / "hardware" / "chain_5ms_session46" / "teacher_5ms_curve.csv"}
TRIES = {**{t: HERE / t / "curve_teacher_5ms.csv" for t in ("second_try", "third_try")},
         **{t: HERE / t / "scores" / "curve_teacher_5ms.csv" for t in ("symmetric", "one_pass", "narrow")},
         "narrow seed1": HERE / "narrow" / "seed1" / "scores" / "curve_teacher_5ms.csv",
         "narrow_noise": HERE / "narrow_noise" / "scores" / "curve_teacher_5ms.csv"}


def binned(path: Path) -> pd.Series:
    """Success over the drone episodes that ended in each 2 M decisions, in %."""
    df = pd.read_csv(path)
    b = (df["interactions"] - 1) // 2_000_000
    return 100 * (df["success_rate"] * df["episodes"]).groupby(b).sum() / df["episodes"].groupby(b).sum()


def main() -> None:
    table = pd.DataFrame({**{t: binned(p) for t, p in TRIES.items() if p.exists()},
                          **{f"main {k}": binned(p) for k, p in MAIN.items()}})
    last = max(binned(p).index.max() for p in TRIES.values() if p.exists())
    table = table.loc[:last]
    table.index = [f"{2 * b}-{2 * b + 2} M" for b in table.index]
    print(table.round(1).to_string())


if __name__ == "__main__":
    main()
