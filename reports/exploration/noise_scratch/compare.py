"""The 5 m/s teacher trained with its held noise at log_std -1.0 from the first decision, and its
student, over 300 forests (evaluation forests, seeds 1001 and 1002): conditions 1, 2 and 4 of the
rule in README.md, against main's recipe's three 5 m/s draws (the shipped teacher,
../hardware/chain_5ms_fixed_seed1/, ../hardware/chain_5ms_session46/), and training success per
4 M decisions against the shipped teacher's. Condition 3 is ``../activation/teacher_actions.py``'s
output (teacher_actions.txt).

    python reports/exploration/noise_scratch/compare.py     # from the repository root
"""

import runpy
from pathlib import Path

HERE = Path(__file__).parent
HARDWARE = HERE.parent / "hardware"
# Loaded by path: several exploration folders hold a compare.py.
entropy = runpy.run_path(str(HERE.parent / "entropy" / "retraining" / "compare.py"), run_name="entropy")
curves = runpy.run_path(str(HERE.parent / "activation" / "compare_curves.py"), run_name="curves")
FAILURES = entropy["FAILURES"]
DRAWS = ("chain_5ms_fixed_seed1", "chain_5ms_session46")  # besides the shipped teacher
MARGIN = 2.0      # condition 1: points above the draws' average
MAX_TIME_OUTS = 15  # condition 2: of 1,500 drones
STUDENT_MARGIN = -2.0  # condition 4: points against the shipped student


def draw(folder: str, policy: str, v: int = 5) -> dict:
    """One of main's chains at ``v`` m/s, scored over the same 300 forests (its fresh/ folder)."""
    return entropy["pooled"]([HARDWARE / folder / "fresh" / f"{policy}_{v}ms{s}.json"
                              for s in ("", "_seed1001", "_seed1002")])


def line(name: str, run: dict) -> str:
    failures = " / ".join(str(run["failures"][k]) for k in FAILURES)
    return (f"  {name}: {run['success']:.2f} %, mean v_x on the evaluation forests {run['mean_vx']:.2f}, "
            f"failures cylinder / drone / map / time-out {failures}")


def teacher_conditions(here: Path, name: str) -> dict:
    """Print the teacher scored in ``here``/scores against main's three draws, and conditions 1
    and 2 (this file's rule; other probes number theirs the same).

    :param here: the probe's folder
    :param name: the teacher's name in the printout
    :return: the teacher's pooled score
    """
    teacher = entropy["ours"](here, "teacher", 5)
    draws = {"shipped": entropy["shipped"]("teacher", 5), **{d: draw(d, "teacher") for d in DRAWS}}
    print("teacher")
    print(line(name, teacher))
    for draw_name, run in draws.items():
        print(line(f"main's recipe, {draw_name}", run))
    average = sum(run["success"] for run in draws.values()) / len(draws)
    bound = average + MARGIN
    print(f"condition 1: {teacher['success']:.2f} % against the draws' average {average:.2f} %; "
          f"at least {bound:.2f} asked: {'met' if teacher['success'] >= bound else 'NOT met'}")
    time_outs = teacher["failures"]["time_out"]
    print(f"condition 2: {time_outs} time-outs, at most {MAX_TIME_OUTS} asked: "
          f"{'met' if time_outs <= MAX_TIME_OUTS else 'NOT met'}")
    return teacher


def student_condition(here: Path, name: str, condition: int, v: int = 5) -> bool | None:
    """Print the ``v`` m/s student scored in ``here``/scores, if any, against the shipped one.

    :param here: the probe's folder
    :param name: the student's name in the printout
    :param condition: the condition's number in the probe's rule
    :param v: the speed
    :return: whether it scores at least the shipped student's less 2 points (None: not scored yet)
    """
    if not (here / "scores" / f"student_{v}ms_seed1002.json").exists():
        print("student: not scored yet")
        return None
    student, shipped = entropy["ours"](here, "student", v), entropy["shipped"]("student", v)
    print("student")
    print(line(name, student))
    print(line("shipped", shipped))
    bound = shipped["success"] + STUDENT_MARGIN
    ok = student["success"] >= bound
    print(f"condition {condition}: at least {bound:.2f} asked: {'met' if ok else 'NOT met'}")
    return ok


def curve_table(here: Path, name: str) -> None:
    """Print training success per 4 M decisions of the teacher in ``here``/scores and the shipped one.

    :param here: the probe's folder
    :param name: the column's heading
    """
    mine = curves["binned"](curves["read_curve"](here / "scores" / "curve_teacher_5ms.csv"))
    shipped = curves["binned"](curves["shipped_curve"](5))
    print(f"  decisions  {name}  shipped")
    for b in mine.index:
        print(f"  {b * 4:3d}-{b * 4 + 4:3d} M  {100 * mine[b]:{len(name)}.1f}  {100 * shipped[b]:7.1f}")


def report(here: Path, heading: str, teacher: str, student: str, column: str,
           condition_4=None, curve_note: str = "") -> None:
    """Print a 5 m/s probe's comparison: the teacher's conditions 1 and 2, ``condition_4`` if
    given (then the student's is condition 5, else 4), the student's, and the training curve.

    :param here: the probe's folder
    :param heading: the first line
    :param teacher: the teacher's name in the printout
    :param student: the student's name in the printout
    :param column: the curve table's heading
    :param condition_4: prints the probe's own condition 4, if it has one
    :param curve_note: appended to the curve table's title
    """
    print(heading)
    if not (here / "scores" / "teacher_5ms_seed1002.json").exists():
        print("teacher: not scored yet")
        return
    teacher_conditions(here, teacher)
    if condition_4 is not None:
        condition_4()
    student_condition(here, student, 4 if condition_4 is None else 5)
    print(f"\n# training success [%] per 4 M decisions{curve_note}")
    curve_table(here, column)


def main() -> None:
    report(HERE, "# 5 m/s, 100 M decisions, 300 forests (1,500 drones) per policy",
           "held at -1.0 from the start", "from the -1.0 teacher", "held at -1.0",
           curve_note=" (each run with its own noise)")

if __name__ == "__main__":
    main()
