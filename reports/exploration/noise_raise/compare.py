"""The teachers whose held noise was raised to log_std -1.0 from 73 M decisions, and their
students, over 300 forests (evaluation forests, seeds 1001 and 1002): conditions 1 and 2 of the
rule in README.md (teachers against the control, ../noise_anneal/control/: main's recipe continued
from the same checkpoints; students against the shipped ones), and training success per 4 M
decisions from 72 M on. Condition 3 is ``../activation/teacher_actions.py``'s output
(teacher_actions.txt).

    python reports/exploration/noise_raise/compare.py     # from the repository root
"""

import runpy
from pathlib import Path

HERE = Path(__file__).parent
CONTROL = HERE.parent / "noise_anneal" / "control"
# Loaded by path: several exploration folders hold a compare.py.
entropy = runpy.run_path(str(HERE.parent / "entropy" / "retraining" / "compare.py"), run_name="entropy")
curves = runpy.run_path(str(HERE.parent / "activation" / "compare_curves.py"), run_name="curves")
FAILURES = entropy["FAILURES"]
SPEEDS = (5, 7)  # the rule's; 3 m/s was run after it failed, for information (no control)
RULE = {"teacher": ("control", +2.0), "student": ("shipped", -2.0)}  # average over SPEEDS, points


def main() -> None:
    print("# 100 M decisions, 300 forests (1,500 drones) per policy")
    for policy in ("teacher", "student"):
        base_name, margin = RULE[policy]
        ours_all, base_all = [], []
        for v in (3, *SPEEDS):
            if not (HERE / "scores" / f"{policy}_{v}ms_seed1002.json").exists():
                print(f"{policy} {v} m/s: not scored yet")
                continue
            runs = {"raised noise": entropy["ours"](HERE, policy, v)}
            if (CONTROL / "scores" / f"{policy}_{v}ms_seed1002.json").exists():
                runs["control"] = entropy["ours"](CONTROL, policy, v)
            runs["shipped"] = entropy["shipped"](policy, v)
            if v in SPEEDS:
                ours_all.append(runs["raised noise"]["success"])
                base_all.append(runs[base_name]["success"])
            print(f"{policy} {v} m/s: " + ", ".join(
                f"{name} {run['success']:.2f} % (mean v_x on the evaluation forests {run['mean_vx']:.2f})"
                for name, run in runs.items()))
            for name, run in runs.items():
                print(f"  failures cylinder / drone / map / time-out, {name}: "
                      + " / ".join(str(run["failures"][k]) for k in FAILURES))
        if len(ours_all) == len(SPEEDS):
            mine, base = sum(ours_all) / len(SPEEDS), sum(base_all) / len(SPEEDS)
            bound = base + margin
            print(f"{policy}s: {mine:.2f} % on average against the {base_name}'s {base:.2f} %; the rule "
                  f"asks for at least {bound:.2f}: {'met' if mine >= bound else 'NOT met'}")

    print("\n# training success [%] per 4 M decisions (each run with its own noise)")
    for v in (3, *SPEEDS):
        path = HERE / "scores" / f"curve_teacher_{v}ms.csv"
        if not path.exists():
            continue
        mine = curves["binned"](curves["read_curve"](path))
        control = CONTROL / "scores" / f"curve_teacher_{v}ms.csv"
        control = curves["binned"](curves["read_curve"](control) if control.exists() else curves["shipped_curve"](v))
        print(f"{v} m/s   decisions  raised noise  {'control' if v in SPEEDS else 'shipped'}")
        for b in mine.index[mine.index >= 18]:
            print(f"      {b * 4:3d}-{b * 4 + 4:3d} M  {100 * mine[b]:12.1f}  {100 * control[b]:7.1f}")


if __name__ == "__main__":
    main()
