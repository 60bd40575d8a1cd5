"""The second draw (seed 1) of the 5 m/s teacher held at log_std -1.0 from the first decision, and
its student, pooled with the first draw (seed 0, ``../``) against main's recipe's three 5 m/s
draws over the same 300 forests (evaluation forests, seeds 1001 and 1002): the rule in README.md.
Condition 4 reads ``../../activation/teacher_actions.py``'s output, kept in teacher_actions.txt.

    python reports/exploration/noise_scratch/seed1/compare.py     # from the repository root
"""

import re
import runpy
from pathlib import Path

HERE = Path(__file__).parent
# Loaded by path: several exploration folders hold a compare.py.
first = runpy.run_path(str(HERE.parent / "compare.py"), run_name="first")
entropy, curves, line = first["entropy"], first["curves"], first["line"]
TEACHER_BOUND = 2.0   # condition 1: points above main's teachers' average
STUDENT_BOUND = 1.0   # condition 2: points above main's students' average
MAX_TIME_OUTS = 15    # condition 3: of this teacher's 1,500 drones
MAX_EDGE, MAX_CHANGE = 10.0, 0.5  # condition 4: % at the +-1 edge per axis, mean change per decision


def mains(policy: str) -> dict:
    """Main's recipe's three 5 m/s draws of ``policy``, each over the 300 forests."""
    return {"shipped": entropy["shipped"](policy, 5),
            **{d: first["draw"](d, policy) for d in first["DRAWS"]}}


def average(runs) -> float:
    runs = list(runs)
    return sum(run["success"] for run in runs) / len(runs)


def verdict(ok: bool) -> str:
    return "met" if ok else "NOT met"


def imitable(path: Path) -> tuple[list[float], list[float]] | None:
    """This teacher's share of commands at the edge [%] and mean change per decision, per axis."""
    if not path.exists():
        return None
    for text in path.read_text().splitlines():
        if text.startswith("reports/exploration/noise_scratch/seed1/"):
            numbers = [re.search(pattern + r"\s*\[([^\]]*)\]", text).group(1).split()
                       for pattern in (r"x/y/z", r"mean \|a_t - a_t-1\|")]
            return [float(x) for x in numbers[0]], [float(x) for x in numbers[1]]
    return None


def side_by_side(policy: str, label: str) -> tuple[dict, float, float]:
    """Print both -1.0 draws of ``policy`` and main's three; return the -1.0 draws and both averages."""
    ours = {"seed 0 (../)": entropy["ours"](HERE.parent, policy, 5),
            "seed 1 (here)": entropy["ours"](HERE, policy, 5)}
    base = mains(policy)
    print(f"{policy}s")
    for name, run in ours.items():
        print(line(f"{label}, {name}", run))
    for name, run in base.items():
        print(line(f"main's recipe, {name}", run))
    return ours, average(ours.values()), average(base.values())


def main() -> None:
    print("# 5 m/s, 100 M decisions, 300 forests (1,500 drones) per policy")
    if not (HERE / "scores" / "teacher_5ms_seed1002.json").exists():
        print("teacher: not scored yet")
        return
    teachers, ours_t, base_t = side_by_side("teacher", "held at -1.0")
    print(f"condition 1: the -1.0 teachers average {ours_t:.2f} % against main's {base_t:.2f} %; "
          f"at least {base_t + TEACHER_BOUND:.2f} asked: {verdict(ours_t >= base_t + TEACHER_BOUND)}")

    if (HERE / "scores" / "student_5ms_seed1002.json").exists():
        _, ours_s, base_s = side_by_side("student", "from the -1.0 teacher")
        ok = ours_s >= base_s + STUDENT_BOUND and ours_t >= base_t
        print(f"condition 2: the students average {ours_s:.2f} % against main's {base_s:.2f} % "
              f"(at least {base_s + STUDENT_BOUND:.2f} asked) and the teachers {ours_t:.2f} % "
              f"(at least {base_t:.2f} asked): {verdict(ok)}")
    else:
        print("students: not scored yet")

    time_outs = teachers["seed 1 (here)"]["failures"]["time_out"]
    print(f"condition 3: {time_outs} time-outs, at most {MAX_TIME_OUTS} asked: "
          f"{verdict(time_outs <= MAX_TIME_OUTS)}")
    actions = imitable(HERE / "teacher_actions.txt")
    if actions is None:
        print("condition 4: teacher_actions.txt not written yet")
    else:
        edge, change = actions
        ok = max(edge) <= MAX_EDGE and max(change) <= MAX_CHANGE
        print(f"condition 4: at the edge x/y/z {edge} % (at most {MAX_EDGE} asked), mean change "
              f"{change} (at most {MAX_CHANGE} asked): {verdict(ok)}")

    print("\n# training success [%] per 4 M decisions (each run with its own noise)")
    binned, read_curve = curves["binned"], curves["read_curve"]
    seed1 = binned(read_curve(HERE / "scores" / "curve_teacher_5ms.csv"))
    seed0 = binned(read_curve(HERE.parent / "scores" / "curve_teacher_5ms.csv"))
    shipped = binned(curves["shipped_curve"](5))
    print("  decisions  seed 1  seed 0  shipped")
    for b in seed1.index:
        print(f"  {b * 4:3d}-{b * 4 + 4:3d} M  {100 * seed1[b]:6.1f}  {100 * seed0[b]:6.1f}  {100 * shipped[b]:7.1f}")


if __name__ == "__main__":
    main()
