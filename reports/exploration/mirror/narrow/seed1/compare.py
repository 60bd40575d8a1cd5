"""The second draw (seed 1) of the 5 m/s teacher with two narrow mirror passes ([180, 180], 100 M
decisions), and its student, pooled with the first draw (seed 0, ``../``) against main's recipe's
three 5 m/s draws over the same 300 forests (evaluation forests, seeds 1001 and 1002): the rule in
README.md. Condition 4 reads ``../../../activation/teacher_actions.py``'s output, kept in
teacher_actions.txt.

    python reports/exploration/mirror/narrow/seed1/compare.py     # from the repository root
"""

import runpy
from pathlib import Path

HERE = Path(__file__).parent
# Loaded by path: several exploration folders hold a compare.py.
draws = runpy.run_path(str(HERE.parents[2] / "noise_scratch" / "draws.py"), run_name="draws")
verdict = draws["verdict"]
TEACHER_BOUND = 2.0  # condition 1: points above main's teachers' average
FOLDERS = {"seed 0 (narrow/)": HERE.parent, "seed 1 (seed1/)": HERE}


def main() -> None:
    _, teachers, _, base = draws["teachers_against_mains"](1, TEACHER_BOUND, FOLDERS,
                                                          "two passes of [180, 180]", "two narrow")
    lowest = min(run["success"] for run in teachers.values())
    print(f"condition 2: the lower narrow teacher {lowest:.2f} %, at least {base:.2f} asked: "
          f"{verdict(lowest >= base)}")
    draws["probes"](HERE, teachers["seed 1 (seed1/)"], (3, 4))
    difference = draws["welch"](teachers.values(), draws["mains"]("teacher").values())
    print(f"information, not a condition: {difference}")
    draws["first"]["student_condition"](HERE, "from this draw's teacher", 5)
    draws["curve_table"](FOLDERS)


if __name__ == "__main__":
    main()
