"""The 5 m/s teacher of main's recipe trained for 250 M decisions, and its student, against main's
recipe's three 100 M draws over the same 300 forests (evaluation forests, seeds 1001 and 1002): the
reading set in README.md before it was scored, the time-outs and imitability recorded beside it
(``../activation/teacher_actions.py``'s output, kept in teacher_actions.txt), and training success
per 4 M decisions against the shipped teacher's.

    python reports/exploration/paper_budget/compare.py     # from the repository root
"""

import runpy
from pathlib import Path

HERE = Path(__file__).parent
# Loaded by path: several exploration folders hold a compare.py.
draws = runpy.run_path(str(HERE.parent / "noise_scratch" / "draws.py"), run_name="draws")
entropy, line = draws["entropy"], draws["line"]
PAPER = 96.0  # the paper's 5 m/s teacher, Table II
MARGIN = 2.0  # points, the margin of every rule so far


def reading(teacher: dict, on_eval_forests: float, base: list[dict]) -> str:
    """Which of README.md's three readings the 250 M ``teacher`` gives against main's ``base`` draws."""
    best, average = max(run["success"] for run in base), draws["average"](base)
    print(f"reading 1 asks for at least {PAPER:.2f} % on the evaluation forests (this teacher "
          f"{on_eval_forests:.2f} %) and at least {best + MARGIN:.2f} % over the 300 forests; "
          f"reading 2 for at least {average + MARGIN:.2f} % over the 300 forests "
          f"(this teacher {teacher['success']:.2f} %)")
    if on_eval_forests >= PAPER and teacher["success"] >= best + MARGIN:
        return "1, the budget closes the gap"
    if teacher["success"] >= average + MARGIN:
        return "2, the budget is part of the gap"
    return "3, the budget is not what is missing"


def main() -> None:
    print("# 5 m/s, 300 forests (1,500 drones) per policy")
    if not draws["scored"](HERE, "teacher"):
        raise SystemExit("teacher: not scored yet")
    teacher = entropy["ours"](HERE, "teacher", 5)
    on_eval_forests = entropy["pooled"]([HERE / "scores" / "teacher_5ms.json"])["success"]
    base = draws["mains"]("teacher")
    print("teachers")
    print(line("main's recipe, 250 M decisions", teacher))
    for name, run in base.items():
        print(line(f"main's recipe, 100 M, {name}", run))
    print(f"reading: {reading(teacher, on_eval_forests, list(base.values()))}")
    print("time-outs and imitability, recorded beside it:")
    draws["probes"](HERE, teacher, (4, 5))

    if draws["scored"](HERE, "student"):
        print("students (for information)")
        print(line("from the 250 M teacher", entropy["ours"](HERE, "student", 5)))
        for name, run in draws["mains"]("student").items():
            print(line(f"main's recipe, {name}", run))
    else:
        print("student: not scored yet")
    draws["curve_table"]({"250 M": HERE})


if __name__ == "__main__":
    main()
