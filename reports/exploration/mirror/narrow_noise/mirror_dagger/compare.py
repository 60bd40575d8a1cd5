"""The two students of DAgger with mirrored minibatches (seeds 0 and 1) against the bar of the rule
in README.md, each beside the unmirrored student of the same teacher (``../scores/``,
``../seed1/scores/``), over the same 300 forests (evaluation forests, seeds 1001 and 1002).
``../beta_095/compare.py`` reads its DAgger change's two students with :func:`main`.

    python reports/exploration/mirror/narrow_noise/mirror_dagger/compare.py     # from the repository root
"""

import json
import runpy
from pathlib import Path

HERE = Path(__file__).parent
# Loaded by path: several exploration folders hold a compare.py.
first = runpy.run_path(str(HERE.parents[2] / "noise_scratch" / "compare.py"), run_name="first")


def wall_time(folder: Path) -> float:
    return json.loads((folder / "scores" / "record_dagger_5ms.json").read_text())["wall_time_s"]


def main(here: Path = HERE, change: str = "mirrored DAgger", baseline: str = "unmirrored") -> None:
    """Print both draws' students in ``here`` (seed 0) and ``here``/seed1 against the bar, each
    beside the β = 0.99, unmirrored student of the same teacher.

    :param change: the DAgger change's name in the printout
    :param baseline: the unchanged DAgger's name
    """
    draws = {"seed 0": (here, here.parent), "seed 1": (here / "seed1", here.parent / "seed1")}
    met = []
    for name, (changed, plain) in draws.items():
        print(f"## {name}")
        met.append(first["student_condition"](changed, f"{change}, {name}", 1))
        if met[-1] is None:
            continue
        print(first["line"](f"{baseline} DAgger, {name}", first["entropy"]["ours"](plain, "student", 5)))
        print(f"reading 3: DAgger {wall_time(changed):,.0f} s against {wall_time(plain):,.0f} s {baseline}")
    if None in met:
        return
    print("rule: " + ("met by both: a candidate for main at 5 m/s (adoption needs a rule of its own)"
                      if all(met) else "NOT met: the recipe stays out of main"))


if __name__ == "__main__":
    main()
