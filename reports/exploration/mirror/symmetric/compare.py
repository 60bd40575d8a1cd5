"""The 5 m/s mirror-equivariant teacher (75 M decisions), and its student, over 300 forests (evaluation forests, seeds 1001 and 1002): conditions 1, 2, 4 and 5 of the rule in
README.md, against main's recipe's three 5 m/s draws (the shipped teacher,
../hardware/chain_5ms_fixed_seed1/, ../hardware/chain_5ms_session46/), and training success per
4 M decisions against the shipped teacher's. Condition 3 is ``../activation/teacher_actions.py``'s
output (teacher_actions.txt).

    python reports/exploration/mirror/compare.py     # from the repository root
"""

import json
import runpy
from pathlib import Path

HERE = Path(__file__).parent
# Loaded by path: several exploration folders hold a compare.py.
scratch = runpy.run_path(str(HERE.parent.parent / "noise_scratch" / "compare.py"), run_name="scratch")
entropy, curves, line = scratch["entropy"], scratch["curves"], scratch["line"]
MAIN_SECONDS = 4666.0  # condition 4: main's recipe, 100 M decisions alone on 2 threads, Zen 3 (../../noise_scratch/)
MAX_TIME_RATIO = 1.05


def main() -> None:
    print("# 5 m/s, 300 forests (1,500 drones) per policy; the symmetric teacher 75 M decisions, main's 100 M")
    if not (HERE / "scores" / "teacher_5ms_seed1002.json").exists():
        print("teacher: not scored yet")
        return
    teacher = entropy["ours"](HERE, "teacher", 5)
    draws = {"shipped": entropy["shipped"]("teacher", 5),
             **{d: scratch["draw"](d, "teacher") for d in scratch["DRAWS"]}}
    print("teacher")
    print(line("mirror-equivariant, 75 M", teacher))
    for name, run in draws.items():
        print(line(f"main's recipe, {name}", run))
    average = sum(run["success"] for run in draws.values()) / len(draws)
    bound = average + scratch["MARGIN"]
    print(f"condition 1: {teacher['success']:.2f} % against the draws' average {average:.2f} %; "
          f"at least {bound:.2f} asked: {'met' if teacher['success'] >= bound else 'NOT met'}")
    time_outs, most = teacher["failures"]["time_out"], scratch["MAX_TIME_OUTS"]
    print(f"condition 2: {time_outs} time-outs, at most {most} asked: "
          f"{'met' if time_outs <= most else 'NOT met'}")
    seconds = json.loads((HERE / "scores" / "record_teacher_5ms.json").read_text())["wall_time_s"]
    ratio = seconds / MAIN_SECONDS
    print(f"condition 4: {seconds:,.0f} s for 75 M decisions, {ratio:.3f} times main's {MAIN_SECONDS:,.0f} s for 100 M; "
          f"at most {MAX_TIME_RATIO} asked: {'met' if ratio <= MAX_TIME_RATIO else 'NOT met'}")

    if (HERE / "scores" / "student_5ms_seed1002.json").exists():
        student, shipped = entropy["ours"](HERE, "student", 5), entropy["shipped"]("student", 5)
        print("student")
        print(line("from the mirror-equivariant teacher", student))
        print(line("shipped", shipped))
        bound = shipped["success"] + scratch["STUDENT_MARGIN"]
        print(f"condition 5: at least {bound:.2f} asked: {'met' if student['success'] >= bound else 'NOT met'}")
    else:
        print("student: not scored yet")

    print("\n# training success [%] per 4 M decisions")
    mine = curves["binned"](curves["read_curve"](HERE / "scores" / "curve_teacher_5ms.csv"))
    shipped = curves["binned"](curves["shipped_curve"](5))
    print("  decisions  symmetric  shipped")
    for b in mine.index:
        print(f"  {b * 4:3d}-{b * 4 + 4:3d} M  {100 * mine[b]:9.1f}  {100 * shipped[b]:7.1f}")


if __name__ == "__main__":
    main()
