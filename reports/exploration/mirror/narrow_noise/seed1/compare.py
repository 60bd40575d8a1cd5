"""The second draw (seed 1) of the 5 m/s teacher with two narrow mirror passes ([180, 180]) held at
log_std -1.0 (100 M decisions), and its student, pooled with the first draw (seed 0, ``../``) over
the same 300 forests (evaluation forests, seeds 1001 and 1002): the rule in README.md against the
250 M teacher (``../../../paper_budget/``) and main's recipe's three 5 m/s draws. Condition 4 reads
``../../../activation/teacher_actions.py``'s output, kept in teacher_actions.txt.

    python reports/exploration/mirror/narrow_noise/seed1/compare.py     # from the repository root
"""

import runpy
from pathlib import Path

from replicate.evaluation.table2 import PAPER as TABLE_II

HERE = Path(__file__).parent
EXPLORATION = HERE.parents[2]
# Loaded by path: several exploration folders hold a compare.py.
draws = runpy.run_path(str(EXPLORATION / "noise_scratch" / "draws.py"), run_name="draws")
first, entropy, line, verdict = draws["first"], draws["entropy"], draws["line"], draws["verdict"]
FOLDERS = {"seed 0 (narrow_noise/)": HERE.parent, "seed 1 (seed1/)": HERE}
PAPER_TABLE_II = TABLE_II[5.0, "teacher"][2]  # % on the evaluation forests, a descriptive reading's bound


def readings(teachers: dict) -> None:
    """Print the two descriptive readings fixed in README.md before this draw was scored."""
    on_eval_forests = {name: entropy["pooled"]([folder / "scores" / "teacher_5ms.json"])["success"]
                       for name, folder in FOLDERS.items()}
    print(f"\nreadings (not conditions): on the evaluation forests "
          + ", ".join(f"{name.split(' (')[0]} {score:.1f} %" for name, score in on_eval_forests.items())
          + f", the paper's {PAPER_TABLE_II:.1f}: "
          + ("both draws reach the paper there" if min(on_eval_forests.values()) >= PAPER_TABLE_II
             else "not both reach the paper"))
    lucky = draws["average"](entropy["ours"](folder, "teacher", 5) for folder in draws["folders"](2).values())
    this, seed_0 = (teachers[name]["success"] for name in ("seed 1 (seed1/)", "seed 0 (narrow_noise/)"))
    print(f"  this draw {this:.2f} % over the 300 forests, the -1.0 draws' average {lucky:.2f}: "
          + (f"the first draw's {seed_0:.2f} % reads as lucky" if this <= lucky else "above it"))


def conditions() -> tuple[dict, list]:
    """Print the teachers and the rule's five conditions.

    :return: the two teachers' pooled scores by name, and the verdicts of conditions 1, 2, 3 and 4
        together, then each student's condition 5 (None where a student is not scored yet)
    """
    teachers, ours, base = draws["side_by_side"]("teacher", "narrow passes held at -1.0", FOLDERS)
    budget = entropy["ours"](EXPLORATION / "paper_budget", "teacher", 5)
    print(line("main's recipe, 250 M decisions (paper_budget/)", budget))
    print(f"condition 1: the two teachers average {ours:.2f} %, at least {budget['success']:.2f} "
          f"asked (the 250 M teacher's): {verdict(ours >= budget['success'])}")
    bound = base + first["MARGIN"]
    lowest = min(run["success"] for run in teachers.values())
    print(f"condition 2: the lower teacher {lowest:.2f} %, at least {bound:.2f} asked (main's "
          f"{base:.2f} + {first['MARGIN']:.0f}): {verdict(lowest >= bound)}")
    verdicts = [ours >= budget["success"], lowest >= bound,
                draws["probes"](HERE, teachers["seed 1 (seed1/)"], (3, 4))]
    for name, folder in FOLDERS.items():
        print(f"the student of {name}:")
        verdicts.append(first["student_condition"](folder, f"from the {name.split(' (')[0]} teacher", 5))
    return teachers, verdicts


def main() -> None:
    print("# 5 m/s, 100 M decisions, 300 forests (1,500 drones) per policy")
    if not draws["scored"](HERE, "teacher"):
        raise SystemExit("teacher: not scored yet")
    teachers, _ = conditions()
    readings(teachers)
    print(f"information, not a condition: "
          f"{draws['welch'](teachers.values(), draws['mains']('teacher').values())}")
    draws["curve_table"](FOLDERS)


if __name__ == "__main__":
    main()
