"""Helpers the later draws' compare.py share (``seed1/``, ``seed2/``, ``../paper_budget/``, ``../mirror/``): the
draws of the 5 m/s teacher held at log_std -1.0 from the first decision, and their students, side
by side with main's recipe's draws over the same 300 forests (evaluation forests, seeds 1001 and
1002; three at 5 m/s, two at 3 and 7), and the probes of each rule's time-out and imitability conditions."""

import functools
import re
import runpy
import statistics
from pathlib import Path

HERE = Path(__file__).parent
# Loaded by path: several exploration folders hold a compare.py.
first = runpy.run_path(str(HERE / "compare.py"), run_name="first")
entropy, curves, line = first["entropy"], first["curves"], first["line"]
MAX_TIME_OUTS = first["MAX_TIME_OUTS"]  # of a teacher's 1,500 drones, as in the first draw's rule
MAX_EDGE, MAX_CHANGE = 10.0, 0.5  # % at the +-1 edge per axis, mean change per decision


def folders(last: int) -> dict[str, Path]:
    """The -1.0 draws with seeds 0 .. ``last``, by label."""
    return {"seed 0 (noise_scratch/)": HERE,
            **{f"seed {s} (seed{s}/)": HERE / f"seed{s}" for s in range(1, last + 1)}}


# main's recipe's chains besides the shipped policies, by speed (../hardware/)
CHAINS = {3: ("chain_3ms_session49",), 5: first["DRAWS"], 7: ("chain_7ms_session48",)}


@functools.cache  # side_by_side and seed2/compare.py's condition 2 both read them
def mains(policy: str, v: int = 5) -> dict:
    """Main's recipe's draws of ``policy`` at ``v`` m/s (three at 5, two at 3 and 7), each over the 300
    forests."""
    return {"shipped": entropy["shipped"](policy, v),
            **{d: first["draw"](d, policy, v) for d in CHAINS[v]}}


def average(runs) -> float:
    runs = list(runs)
    return sum(run["success"] for run in runs) / len(runs)


def welch(ours, base) -> str:
    """The difference of the two sets of draws' mean success and its Welch t (information, not a
    condition of any rule)."""
    ours, base = [run["success"] for run in ours], [run["success"] for run in base]
    difference = statistics.mean(ours) - statistics.mean(base)
    spread = [statistics.stdev(x) for x in (ours, base)]
    se = (spread[0] ** 2 / len(ours) + spread[1] ** 2 / len(base)) ** 0.5
    return (f"difference {difference:+.2f} points, standard deviations {spread[0]:.2f} "
            f"against {spread[1]:.2f}, Welch t {difference / se:.2f}")


def verdict(ok: bool) -> str:
    return "met" if ok else "NOT met"


def scored(folder: Path, policy: str, v: int = 5) -> bool:
    return (folder / "scores" / f"{policy}_{v}ms_seed1002.json").exists()


def side_by_side(policy: str, label: str, draws: dict[str, Path]) -> tuple[dict, float, float]:
    """Print the -1.0 ``draws`` of ``policy`` and main's three; return the -1.0 runs and both averages."""
    ours = {name: entropy["ours"](folder, policy, 5) for name, folder in draws.items()}
    base = mains(policy)
    print(f"{policy}s")
    for name, run in ours.items():
        print(line(f"{label}, {name}", run))
    for name, run in base.items():
        print(line(f"main's recipe, {name}", run))
    return ours, average(ours.values()), average(base.values())


def imitable(folder: Path, v: int = 5) -> tuple[list[float], list[float]] | None:
    """The share of commands at the edge [%] and mean change per decision, per axis, of the ``v`` m/s
    teacher in ``folder``, from the teacher_actions.txt kept there."""
    path = folder / "teacher_actions.txt"
    if not path.exists():
        return None
    policy = str((folder / "teachers" / f"teacher_{v}ms").relative_to(HERE.parents[2]))
    for text in path.read_text().splitlines():
        if text.startswith(policy + " "):
            numbers = [re.search(pattern + r"\s*\[([^\]]*)\]", text).group(1).split()
                       for pattern in (r"x/y/z", r"mean \|a_t - a_t-1\|")]
            return [float(x) for x in numbers[0]], [float(x) for x in numbers[1]]
    return None


def probes(folder: Path, teacher: dict, numbers: tuple[int, int], v: int = 5) -> bool:
    """Print the time-out and imitability conditions (numbered ``numbers``) for the ``v`` m/s teacher
    in ``folder``; return whether both hold."""
    time_outs = teacher["failures"]["time_out"]
    print(f"condition {numbers[0]}: {time_outs} time-outs, at most {MAX_TIME_OUTS} asked: "
          f"{verdict(time_outs <= MAX_TIME_OUTS)}")
    return imitable_condition(folder, numbers[1], v) and time_outs <= MAX_TIME_OUTS


def imitable_condition(folder: Path, number: int, v: int = 5) -> bool:
    """Print the imitability condition (numbered ``number``) for the ``v`` m/s teacher in ``folder``;
    return whether it holds (False while teacher_actions.txt has no line for it)."""
    actions = imitable(folder, v)
    if actions is None:
        print(f"condition {number}: teacher_actions.txt has no line for teacher_{v}ms yet")
        return False
    edge, change = actions
    ok = max(edge) <= MAX_EDGE and max(change) <= MAX_CHANGE
    print(f"condition {number}: at the edge x/y/z {edge} % (at most {MAX_EDGE} asked), mean change "
          f"{change} (at most {MAX_CHANGE} asked): {verdict(ok)}")
    return ok


def curve_table(draws: dict[str, Path], v: int = 5) -> None:
    """Print training success per 4 M decisions of the ``draws`` at ``v`` m/s and of the shipped
    teacher (nan past its 100 M)."""
    print("\n# training success [%] per 4 M decisions (each run with its own noise)")
    binned, read_curve = curves["binned"], curves["read_curve"]
    runs = [binned(read_curve(folder / "scores" / f"curve_teacher_{v}ms.csv")) for folder in draws.values()]
    shipped = binned(curves["shipped_curve"](v))
    print("  decisions  " + "  ".join(name.split(" (")[0] for name in draws) + "  shipped")
    for b in runs[-1].index:
        print(f"  {b * 4:3d}-{b * 4 + 4:3d} M  " + "  ".join(f"{100 * run[b]:6.1f}" for run in runs)
              + f"  {100 * shipped.get(b, float('nan')):7.1f}")


def teachers_against_mains(last: int, bound: float, draws: dict[str, Path] | None = None,
                           label: str = "held at -1.0", kind: str = "-1.0") -> tuple[dict, dict, float, float]:
    """Print the teachers of the draws beside main's three and the condition that they average
    ``bound`` points above main's; return the draws' folders, their teachers and both averages.
    Exits while the last draw's teacher is not scored.

    :param last: the -1.0 draws with seeds 0 .. ``last``, unless ``draws`` is given
    :param draws: another recipe's draws' folders, by label
    :param label: the draws' name in the teacher lines
    :param kind: the draws' name in the condition's line
    """
    print("# 5 m/s, 100 M decisions, 300 forests (1,500 drones) per policy")
    draws = folders(last) if draws is None else draws
    if not scored(list(draws.values())[-1], "teacher"):
        raise SystemExit("teacher: not scored yet")
    teachers, ours, base = side_by_side("teacher", label, draws)
    print(f"condition 1: the {kind} teachers average {ours:.2f} % against main's {base:.2f} %; "
          f"at least {base + bound:.2f} asked: {verdict(ours >= base + bound)}")
    return draws, teachers, ours, base
