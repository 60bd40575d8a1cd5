"""The 3 and 7 m/s students of DAgger with beta = 0.95 against condition A of the rule in README.md
(the shipped student's rate over the same 300 forests less 2 points).

    python reports/exploration/beta_095/compare.py     # from the repository root
"""

import json
import runpy
from pathlib import Path

HERE = Path(__file__).parent
# Loaded by path: several exploration folders hold a compare.py.
first = runpy.run_path(str(HERE.parent / "noise_scratch" / "compare.py"), run_name="first")


def main() -> None:
    met = []
    for v in (3, 7):
        print(f"## {v} m/s")
        met.append(first["student_condition"](HERE, f"beta 0.95, {v} m/s", "A", v))
        record = HERE / "scores" / f"record_dagger_{v}ms.json"
        if record.exists():
            r = json.loads(record.read_text())
            print(f"best validation {r['best_validation_success_rate']:.3f} at iteration "
                  f"{r['best_iteration']}, {r['wall_time_s']:,.0f} s")
    if None not in met:
        print("condition A: " + ("met" if all(met) else "NOT met"))


if __name__ == "__main__":
    main()
