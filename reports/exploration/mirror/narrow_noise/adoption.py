"""The rule for adopting the narrow mirror passes held at log_std -1.0 into main (README.md, "Rule
for 3 and 7 m/s and for adoption into main"), as far as it has been scored: the second 5 m/s draw's
five conditions (``seed1/compare.py``), then at 3 and 7 m/s this folder's seed-0 teachers against
main's recipe's two draws over the same 300 forests (evaluation forests, seeds 1001 and 1002), their
time-outs, imitability (``../../activation/teacher_actions.py``'s output, kept in teacher_actions.txt)
and mean v_x, and every speed's student against the shipped one; last the descriptive readings.

    python reports/exploration/mirror/narrow_noise/adoption.py     # from the repository root
"""

import json
import runpy
from pathlib import Path

from replicate.evaluation.table2 import PAPER as TABLE_II, VX_TOLERANCE

HERE = Path(__file__).parent
MAIN = HERE.parents[3]
# Loaded by path: several exploration folders hold a compare.py.
draws = runpy.run_path(str(HERE.parents[1] / "noise_scratch" / "draws.py"), run_name="draws")
first, entropy, line, verdict = draws["first"], draws["entropy"], draws["line"], draws["verdict"]
SPEEDS = (3, 5, 7)
NEW_SPEEDS = (3, 7)  # the 5 m/s teachers answer to seed1/'s rule


def condition_1() -> bool | None:
    """Print seed1/compare.py's conditions; return whether all five are met for both draws (None:
    none missed, but not both students scored)."""
    print("condition 1, seed1/compare.py's five conditions at 5 m/s:")
    seed1 = runpy.run_path(str(HERE / "seed1" / "compare.py"), run_name="seed1")
    _, verdicts = seed1["conditions"]()
    if False not in verdicts and None in verdicts:
        print("condition 1: not all of it scored yet")
        return None
    print(f"condition 1: {verdict(all(verdicts))}")
    return all(verdicts)


def vx_condition(teacher: dict, v: int) -> bool:
    """Print condition 4 at ``v`` m/s: mean v_x on the evaluation forests within the paper's tolerance,
    or on the side of main's shipped teacher's and no further from the paper's than it."""
    paper = TABLE_II[float(v), "teacher"][0]
    shipped = entropy["shipped"]("teacher", v)["mean_vx"]
    low, high = min((1 - VX_TOLERANCE) * paper, shipped), max((1 + VX_TOLERANCE) * paper, shipped)
    ok = low <= teacher["mean_vx"] <= high
    print(f"condition 4: mean v_x on the evaluation forests {teacher['mean_vx']:.2f} m/s, "
          f"{low:.2f}-{high:.2f} asked (paper {paper:.2f}, main's shipped {shipped:.2f}): {verdict(ok)}")
    return ok


def teacher_conditions(v: int) -> bool | None:
    """Print conditions 2-4 for the ``v`` m/s teacher; return whether all hold (None: not scored)."""
    if not draws["scored"](HERE, "teacher", v):
        print("teacher: not scored yet")
        return None
    teacher = entropy["ours"](HERE, "teacher", v)
    base = draws["mains"]("teacher", v)
    print("teachers")
    print(line("narrow passes held at -1.0, seed 0", teacher))
    for name, run in base.items():
        print(line(f"main's recipe, {name}", run))
    bound = draws["average"](base.values()) + first["MARGIN"]
    ok = teacher["success"] >= bound
    print(f"condition 2: {teacher['success']:.2f} %, at least {bound:.2f} asked (main's two draws' "
          f"average + {first['MARGIN']:.0f}): {verdict(ok)}")
    ok_probes = draws["probes"](HERE, teacher, (3, 3), v)
    ok_vx = vx_condition(teacher, v)  # printed whatever the others say
    return ok and ok_probes and ok_vx


def student_condition(v: int) -> bool | None:
    """Print condition 5 at ``v`` m/s; return whether it holds (None: not scored)."""
    return first["student_condition"](HERE, "from the seed-0 teacher", 5, v)


def readings() -> None:
    """Print the descriptive readings fixed with the rule: each teacher on the evaluation forests
    against the paper's Table II, and the chains' wall time against the issue's 2 h."""
    print("\nreadings (not conditions)")
    for v in NEW_SPEEDS:
        if draws["scored"](HERE, "teacher", v):
            score = entropy["pooled"]([HERE / "scores" / f"teacher_{v}ms.json"])["success"]
            paper = TABLE_II[float(v), "teacher"][2]
            print(f"  {v} m/s teacher on the evaluation forests {score:.1f} %, the paper's {paper:.1f}: "
                  + ("reaches the paper there" if score >= paper else "below the paper there"))
    for v in SPEEDS:
        records = [HERE / "scores" / f"record_{stage}_{v}ms.json" for stage in ("teacher", "dagger")]
        if not all(path.exists() for path in records):
            print(f"  {v} m/s chain: not all of it has run yet")
            continue
        teacher, dagger = (json.loads(path.read_text()) for path in records)
        # The student's pre-training does not depend on the teacher: main's shipped run is reused.
        pretrain = json.loads((MAIN / "reports" / "training" / f"student_pretrain_{v}ms.json").read_text())
        total = teacher["wall_time_s"] + pretrain["wall_time_s"] + dagger["wall_time_s"]
        print(f"  {v} m/s chain: teacher {teacher['wall_time_s']:.0f} s on {teacher['torch_threads']} "
              f"thread(s), pre-training {pretrain['wall_time_s']:.0f} s (main's), DAgger "
              f"{dagger['wall_time_s']:.0f} s on {dagger['torch_threads']}: {total / 3600:.2f} h "
              f"before evaluation, against the issue's 2 h")


def main() -> None:
    results = [condition_1()]
    for v in SPEEDS:
        print(f"\n# {v} m/s, 300 forests (1,500 drones) per policy")
        if v in NEW_SPEEDS:
            results.append(teacher_conditions(v))
        results.append(student_condition(v))
    readings()
    if all(results):
        print("\nthe rule for adoption: met")
    else:
        print("\nthe rule for adoption: " + ("NOT met" if False in results else "not all of it scored yet"))


if __name__ == "__main__":
    main()
