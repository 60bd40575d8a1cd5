"""The teachers whose held noise falls over the final anneal, and their students, against the
shipped policies over 300 forests (evaluation forests, seeds 1001 and 1002): conditions 1 and 2 of
the rule in README.md, the control (control.sh: main's recipe continued from the same 73 M
checkpoints on the same machine) where it was scored, and training success per 4 M decisions from
72 M on. Condition 3 is
``../activation/teacher_actions.py``'s output (teacher_actions.txt).

    python reports/exploration/noise_anneal/compare.py     # from the repository root
"""

import runpy
from pathlib import Path

HERE = Path(__file__).parent
# Loaded by path: several exploration folders hold a compare.py.
entropy = runpy.run_path(str(HERE.parent / "entropy" / "retraining" / "compare.py"), run_name="entropy")
curves = runpy.run_path(str(HERE.parent / "activation" / "compare_curves.py"), run_name="curves")
FAILURES = entropy["FAILURES"]
SPEEDS = (5, 7)
RULE = {"teacher": +2.0, "student": -2.0}  # average over SPEEDS against the shipped, points


def main() -> None:
    print("# 100 M decisions, 300 forests (1,500 drones) per policy")
    for policy in ("teacher", "student"):
        ours_all, shipped_all = [], []
        for v in SPEEDS:
            if not (HERE / "scores" / f"{policy}_{v}ms_seed1002.json").exists():
                print(f"{policy} {v} m/s: not scored yet")
                continue
            a, b = entropy["ours"](HERE, policy, v), entropy["shipped"](policy, v)
            ours_all.append(a["success"])
            shipped_all.append(b["success"])
            print(f"{policy} {v} m/s: falling noise {a['success']:.2f} % against shipped {b['success']:.2f} % "
                  f"({a['success'] - b['success']:+.2f}); mean v_x on the evaluation forests "
                  f"{a['mean_vx']:.2f} against {b['mean_vx']:.2f}")
            runs = [("falling noise", a), ("shipped", b)]
            if (HERE / "control" / "scores" / f"{policy}_{v}ms_seed1002.json").exists():
                c = entropy["ours"](HERE / "control", policy, v)
                runs.append(("control", c))
                print(f"  control {c['success']:.2f} % (mean v_x on the evaluation forests {c['mean_vx']:.2f})")
            for name, run in runs:
                print(f"  failures cylinder / drone / map / time-out, {name}: "
                      + " / ".join(str(run["failures"][k]) for k in FAILURES))
        if len(ours_all) == len(SPEEDS):
            mine, base = sum(ours_all) / len(SPEEDS), sum(shipped_all) / len(SPEEDS)
            bound = base + RULE[policy]
            print(f"{policy}s: {mine:.2f} % on average against {base:.2f} %; the rule asks for at least "
                  f"{bound:.2f}: {'met' if mine >= bound else 'NOT met'}")

    print("\n# training success [%] per 4 M decisions")
    for v in SPEEDS:
        path = HERE / "scores" / f"curve_teacher_{v}ms.csv"
        if not path.exists():
            continue
        mine = curves["binned"](curves["read_curve"](path))
        base = curves["binned"](curves["shipped_curve"](v))
        print(f"{v} m/s   decisions  falling noise  shipped")
        for b in mine.index[mine.index >= 18]:
            print(f"      {b * 4:3d}-{b * 4 + 4:3d} M  {100 * mine[b]:13.1f}  {100 * base[b]:7.1f}")


if __name__ == "__main__":
    main()
