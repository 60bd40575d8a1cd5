"""The third draw (seed 2) of the 5 m/s teacher held at log_std -1.0 from the first decision, and
its student, with the first two (seed 0, ``../``; seed 1, ``../seed1/``) against main's recipe's
three 5 m/s draws over the same 300 forests (evaluation forests, seeds 1001 and 1002): the rule in
README.md. Condition 4 reads ``../../activation/teacher_actions.py``'s output, kept in
teacher_actions.txt.

    python reports/exploration/noise_scratch/seed2/compare.py     # from the repository root
"""

import runpy
from pathlib import Path

HERE = Path(__file__).parent
draws = runpy.run_path(str(HERE.parent / "draws.py"), run_name="draws")
verdict = draws["verdict"]
TEACHER_BOUND = 2.0   # condition 1: points above main's teachers' average


def main() -> None:
    folders, teachers, _, _ = draws["teachers_against_mains"](2, TEACHER_BOUND)
    this = list(folders)[-1]

    main_teachers = draws["mains"]("teacher").values()
    print(f"  (information: {draws['welch'](teachers.values(), main_teachers)})")
    best = max(run["success"] for run in main_teachers)
    teacher_ok = teachers[this]["success"] >= best
    if draws["scored"](HERE, "student"):
        students, _, base_s = draws["side_by_side"]("student", "from the -1.0 teacher", folders)
        student = students[this]["success"]
        print(f"  (information: {draws['welch'](students.values(), draws['mains']('student').values())})")
        print(f"condition 2: this teacher {teachers[this]['success']:.2f} % (at least main's best "
              f"{best:.2f} asked) and its student {student:.2f} % (at least main's average "
              f"{base_s:.2f} asked): {verdict(teacher_ok and student >= base_s)}")
    else:
        print(f"condition 2: this teacher {teachers[this]['success']:.2f} % (at least {best:.2f} asked: "
              f"{verdict(teacher_ok)}); its student not scored yet")
    draws["probes"](HERE, teachers[this], (3, 4))
    draws["curve_table"](folders)


if __name__ == "__main__":
    main()
