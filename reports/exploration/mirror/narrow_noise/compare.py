"""The 5 m/s teacher with two narrow mirror passes ([180, 180]) held at log_std -1.0 from the first
decision (100 M decisions), and its student, over 300 forests (evaluation forests, seeds 1001 and
1002): the rule in README.md against main's recipe's three 5 m/s draws, the two ingredients' draws
(``../narrow/``, ``../../noise_scratch/``) beside it, and training success per 4 M decisions.
Condition 3 reads ``../../activation/teacher_actions.py``'s output, kept in teacher_actions.txt.

    python reports/exploration/mirror/narrow_noise/compare.py     # from the repository root
"""

import runpy
from pathlib import Path

HERE = Path(__file__).parent
# Loaded by path: several exploration folders hold a compare.py.
draws = runpy.run_path(str(HERE.parents[1] / "noise_scratch" / "draws.py"), run_name="draws")
first, entropy, line, average = draws["first"], draws["entropy"], draws["line"], draws["average"]
INGREDIENTS = {"two narrow passes": {"seed 0 (../narrow/)": HERE.parent / "narrow",
                                     "seed 1 (../narrow/seed1/)": HERE.parent / "narrow" / "seed1"},
               "held at -1.0": draws["folders"](2)}


def ingredients(teacher: dict) -> None:
    """Print each ingredient's teachers and average, and the reading fixed in README.md."""
    means = {}
    for recipe, folders in INGREDIENTS.items():
        runs = [entropy["ours"](folder, "teacher", 5) for folder in folders.values()]
        for name, run in zip(folders, runs):
            print(line(f"{recipe}, {name}", run))
        means[recipe] = average(runs)
        print(f"  {recipe}: {means[recipe]:.2f} % on average")
    low, high = min(means.values()), max(means.values())
    reading = ("the gains add, at least in part" if teacher["success"] >= high else
               "the gains do not add" if teacher["success"] <= low else "between the two ingredients")
    print(f"reading (not a condition): {teacher['success']:.2f} % against the ingredients' averages "
          f"{low:.2f} and {high:.2f} %: {reading}")


def main() -> None:
    print("# 5 m/s, 100 M decisions, 300 forests (1,500 drones) per policy")
    if not draws["scored"](HERE, "teacher"):
        raise SystemExit("teacher: not scored yet")
    teacher = first["teacher_conditions"](HERE, "narrow passes held at -1.0")  # conditions 1 and 2
    draws["imitable_condition"](HERE, 3)
    print("the ingredients")
    ingredients(teacher)
    first["student_condition"](HERE, "from the narrow -1.0 teacher", 4)
    seed_0 = {recipe: next(iter(folders.values())) for recipe, folders in INGREDIENTS.items()}
    # Labels padded to the table's 6-wide columns (curve_table prints the text before " (").
    draws["curve_table"]({"  both (narrow_noise/)": HERE, "narrow (seed 0)": seed_0["two narrow passes"],
                          "  -1.0 (seed 0)": seed_0["held at -1.0"]})


if __name__ == "__main__":
    main()
