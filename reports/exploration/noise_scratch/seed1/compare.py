"""The second draw (seed 1) of the 5 m/s teacher held at log_std -1.0 from the first decision, and
its student, pooled with the first draw (seed 0, ``../``) against main's recipe's three 5 m/s
draws over the same 300 forests (evaluation forests, seeds 1001 and 1002): the rule in README.md.
Condition 4 reads ``../../activation/teacher_actions.py``'s output, kept in teacher_actions.txt.

    python reports/exploration/noise_scratch/seed1/compare.py     # from the repository root
"""

import runpy
from pathlib import Path

HERE = Path(__file__).parent
draws = runpy.run_path(str(HERE.parent / "draws.py"), run_name="draws")
verdict = draws["verdict"]
TEACHER_BOUND = 2.0   # condition 1: points above main's teachers' average
STUDENT_BOUND = 1.0   # condition 2: points above main's students' average


def main() -> None:
    folders, teachers, ours_t, base_t = draws["teachers_against_mains"](1, TEACHER_BOUND)

    if draws["scored"](HERE, "student"):
        _, ours_s, base_s = draws["side_by_side"]("student", "from the -1.0 teacher", folders)
        ok = ours_s >= base_s + STUDENT_BOUND and ours_t >= base_t
        print(f"condition 2: the students average {ours_s:.2f} % against main's {base_s:.2f} % "
              f"(at least {base_s + STUDENT_BOUND:.2f} asked) and the teachers {ours_t:.2f} % "
              f"(at least {base_t:.2f} asked): {verdict(ok)}")
    else:
        print("students: not scored yet")
    draws["probes"](HERE, teachers[list(folders)[-1]], (3, 4))
    draws["curve_table"](folders)


if __name__ == "__main__":
    main()
