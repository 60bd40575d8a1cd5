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


def main() -> None:
    print("# 5 m/s, 100 M decisions, 300 forests (1,500 drones) per policy")
    if not (HERE / "scores" / "teacher_5ms_seed1002.json").exists():
        print("teacher: not scored yet")
        return
    teacher = entropy["ours"](HERE, "teacher", 5)
    draws = {"shipped": entropy["shipped"]("teacher", 5), **{d: draw(d, "teacher") for d in DRAWS}}
    print("teacher")
    print(line("held at -1.0 from the start", teacher))
    for name, run in draws.items():
        print(line(f"main's recipe, {name}", run))
    average = sum(run["success"] for run in draws.values()) / len(draws)
    bound = average + MARGIN
    print(f"condition 1: {teacher['success']:.2f} % against the draws' average {average:.2f} %; "
          f"at least {bound:.2f} asked: {'met' if teacher['success'] >= bound else 'NOT met'}")
    time_outs = teacher["failures"]["time_out"]
    print(f"condition 2: {time_outs} time-outs, at most {MAX_TIME_OUTS} asked: "
          f"{'met' if time_outs <= MAX_TIME_OUTS else 'NOT met'}")

    if (HERE / "scores" / "student_5ms_seed1002.json").exists():
        student, shipped = entropy["ours"](HERE, "student", 5), entropy["shipped"]("student", 5)
        print("student")
        print(line("from the -1.0 teacher", student))
        print(line("shipped", shipped))
        bound = shipped["success"] + STUDENT_MARGIN
        print(f"condition 4: at least {bound:.2f} asked: {'met' if student['success'] >= bound else 'NOT met'}")
    else:
        print("student: not scored yet")

    print("\n# training success [%] per 4 M decisions (each run with its own noise)")
    mine = curves["binned"](curves["read_curve"](HERE / "scores" / "curve_teacher_5ms.csv"))
    shipped = curves["binned"](curves["shipped_curve"](5))
    print("  decisions  held at -1.0  shipped")
    for b in mine.index:
        print(f"  {b * 4:3d}-{b * 4 + 4:3d} M  {100 * mine[b]:12.1f}  {100 * shipped[b]:7.1f}")


if __name__ == "__main__":
    main()
