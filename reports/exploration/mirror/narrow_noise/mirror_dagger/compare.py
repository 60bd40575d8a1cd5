"""The two students of DAgger with mirrored minibatches (seeds 0 and 1) against the bar of the rule
in README.md, each beside the unmirrored student of the same teacher (``../scores/``,
``../seed1/scores/``), over the same 300 forests (evaluation forests, seeds 1001 and 1002).

    python reports/exploration/mirror/narrow_noise/mirror_dagger/compare.py     # from the repository root
"""

import json
import runpy
from pathlib import Path

HERE = Path(__file__).parent
# Loaded by path: several exploration folders hold a compare.py.
first = runpy.run_path(str(HERE.parents[2] / "noise_scratch" / "compare.py"), run_name="first")
DRAWS = {"seed 0": (HERE, HERE.parent), "seed 1": (HERE / "seed1", HERE.parent / "seed1")}


def wall_time(folder: Path) -> float:
    return json.loads((folder / "scores" / "record_dagger_5ms.json").read_text())["wall_time_s"]


def main() -> None:
    met = []
    for name, (mirrored, plain) in DRAWS.items():
        print(f"## {name}")
        met.append(first["student_condition"](mirrored, f"mirrored DAgger, {name}", 1))
        if met[-1] is None:
            continue
        print(first["line"](f"unmirrored DAgger, {name}", first["entropy"]["ours"](plain, "student", 5)))
        print(f"reading 3: DAgger {wall_time(mirrored):,.0f} s against {wall_time(plain):,.0f} s unmirrored")
    if None in met:
        return
    print("rule: " + ("met by both: a candidate for main at 5 m/s (adoption needs a rule of its own)"
                      if all(met) else "NOT met: the recipe stays out of main"))


if __name__ == "__main__":
    main()
