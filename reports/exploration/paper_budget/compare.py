"""The teachers of main's recipe trained for 250 M decisions (5 m/s, then 7, then 3), and their
students, against main's recipe's 100 M draws at the same speed over the same 300 forests
(evaluation forests, seeds 1001 and 1002): the readings set in README.md before each was scored,
the time-outs and imitability recorded beside them (``../activation/teacher_actions.py``'s output,
kept in teacher_actions.txt), and training success per 4 M decisions against the shipped teacher's.

    python reports/exploration/paper_budget/compare.py     # from the repository root
"""

import runpy
from pathlib import Path

from replicate.evaluation.table2 import PAPER as TABLE_II, VX_TOLERANCE

HERE = Path(__file__).parent
# Loaded by path: several exploration folders hold a compare.py.
draws = runpy.run_path(str(HERE.parent / "noise_scratch" / "draws.py"), run_name="draws")
entropy, line = draws["entropy"], draws["line"]
# the paper's teachers (Table II): success [%], mean v_x, in the order the runs were made
_ROWS = {v: TABLE_II[float(v), "teacher"] for v in (5, 7, 3)}
PAPER = {v: (row[2], row[0]) for v, row in _ROWS.items()}
MARGIN = 2.0  # points, the margin of every rule so far


def reading(teacher: dict, on_eval_forests: float, base: list[dict], v: int) -> str:
    """Which of README.md's three readings the 250 M ``teacher`` at ``v`` m/s gives against main's
    ``base`` draws."""
    best, average = max(run["success"] for run in base), draws["average"](base)
    print(f"reading 1 asks for at least {PAPER[v][0]:.2f} % on the evaluation forests (this teacher "
          f"{on_eval_forests:.2f} %) and at least {best + MARGIN:.2f} % over the 300 forests; "
          f"reading 2 for at least {average + MARGIN:.2f} % over the 300 forests "
          f"(this teacher {teacher['success']:.2f} %)")
    if on_eval_forests >= PAPER[v][0] and teacher["success"] >= best + MARGIN:
        return "1, the budget closes the gap"
    if teacher["success"] >= average + MARGIN:
        return "2, the budget is part of the gap"
    return "3, the budget is not what is missing"


def report(v: int) -> None:
    """Print the comparison at ``v`` m/s, as far as it has been scored."""
    print(f"# {v} m/s, 300 forests (1,500 drones) per policy")
    if not draws["scored"](HERE, "teacher", v):
        print("teacher: not scored yet")
        return
    teacher = entropy["ours"](HERE, "teacher", v)
    on_eval_forests = entropy["pooled"]([HERE / "scores" / f"teacher_{v}ms.json"])["success"]
    base = draws["mains"]("teacher", v)
    print("teachers")
    print(line("main's recipe, 250 M decisions", teacher))
    for name, run in base.items():
        print(line(f"main's recipe, 100 M, {name}", run))
    print(f"reading: {reading(teacher, on_eval_forests, list(base.values()), v)}")
    print("time-outs and imitability, recorded beside it:")
    draws["probes"](HERE, teacher, (4, 5), v)
    low, high = (1 - VX_TOLERANCE) * PAPER[v][1], (1 + VX_TOLERANCE) * PAPER[v][1]
    print(f"mean v_x on the evaluation forests {teacher['mean_vx']:.2f} m/s, the paper's "
          f"{PAPER[v][1]:.2f} (within {100 * VX_TOLERANCE:.0f} %: {low:.2f}-{high:.2f})")

    if draws["scored"](HERE, "student", v):
        print("students (for information)")
        print(line("from the 250 M teacher", entropy["ours"](HERE, "student", v)))
        for name, run in draws["mains"]("student", v).items():
            print(line(f"main's recipe, {name}", run))
    else:
        print("student: not scored yet")
    draws["curve_table"]({"250 M": HERE}, v)


if __name__ == "__main__":
    for speed in PAPER:
        report(speed)
        print()
