"""The second draw (seed 1) of the 5 m/s teacher with two narrow mirror passes ([180, 180]) held at
log_std -1.0 (100 M decisions), and its student, pooled with the first draw (seed 0, ``../``) over
the same 300 forests (evaluation forests, seeds 1001 and 1002): the rule in README.md against the
250 M teacher (``../../../paper_budget/``) and main's recipe's three 5 m/s draws. Condition 4 reads
``../../../activation/teacher_actions.py``'s output, kept in teacher_actions.txt.

    python reports/exploration/mirror/narrow_noise/seed1/compare.py     # from the repository root
"""

import runpy
from pathlib import Path

HERE = Path(__file__).parent
EXPLORATION = HERE.parents[2]
# Loaded by path: several exploration folders hold a compare.py.
draws = runpy.run_path(str(EXPLORATION / "noise_scratch" / "draws.py"), run_name="draws")
first, entropy, line, verdict = draws["first"], draws["entropy"], draws["line"], draws["verdict"]
FOLDERS = {"seed 0 (narrow_noise/)": HERE.parent, "seed 1 (seed1/)": HERE}
PAPER_TABLE_II = 96.0  # % on the evaluation forests, the descriptive reading's bound
LUCKY = 94.82  # %, the -1.0 draws' average over 300 forests (noise_scratch/), the descriptive reading's bound


def main() -> None:
    print("# 5 m/s, 100 M decisions, 300 forests (1,500 drones) per policy")
    if not draws["scored"](HERE, "teacher"):
        raise SystemExit("teacher: not scored yet")
    teachers, ours, base = draws["side_by_side"]("teacher", "narrow passes held at -1.0", FOLDERS)
    budget = entropy["ours"](EXPLORATION / "paper_budget", "teacher", 5)
    print(line("main's recipe, 250 M decisions (paper_budget/)", budget))
    print(f"condition 1: the two teachers average {ours:.2f} %, at least {budget['success']:.2f} "
          f"asked (the 250 M teacher's): {verdict(ours >= budget['success'])}")
    bound = base + first["MARGIN"]
    lowest = min(run["success"] for run in teachers.values())
    print(f"condition 2: the lower teacher {lowest:.2f} %, at least {bound:.2f} asked (main's "
          f"{base:.2f} + {first['MARGIN']:.0f}): {verdict(lowest >= bound)}")
    draws["probes"](HERE, teachers["seed 1 (seed1/)"], (3, 4))
    for name, folder in FOLDERS.items():
        print(f"the student of {name}:")
        first["student_condition"](folder, f"from the {name.split(' (')[0]} teacher", 5)

    this = teachers["seed 1 (seed1/)"]
    on_eval_forests = entropy["pooled"]([HERE / "scores" / "teacher_5ms.json"])["success"]
    print(f"\nreadings (not conditions): this draw {on_eval_forests:.1f} % on the evaluation forests, "
          f"the paper's {PAPER_TABLE_II:.1f}: "
          + ("both draws reach the paper there" if on_eval_forests >= PAPER_TABLE_II else "below the paper"))
    print(f"  this draw {this['success']:.2f} % over the 300 forests, the -1.0 draws' average {LUCKY:.2f}: "
          + ("the first draw's 97.53 % reads as lucky" if this["success"] <= LUCKY else "above it"))
    print(f"information, not a condition: "
          f"{draws['welch'](teachers.values(), draws['mains']('teacher').values())}")
    draws["curve_table"](FOLDERS)


if __name__ == "__main__":
    main()
