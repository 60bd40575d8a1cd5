"""The ent_coef 0.01 probes against the shipped teachers' own first 20 M decisions: evaluation
success (the rule of README.md), failures, the action noise they ended with, and training success
per 4 M decisions.

    python reports/exploration/entropy/compare.py     # from the repository root
"""

import io
import json
import sys
import zipfile
from pathlib import Path

import torch

HERE = Path(__file__).parent
sys.path.insert(0, str(HERE.parent / "activation"))
from compare_curves import binned, read_curve, shipped_curve  # noqa: E402

BASELINE = HERE.parent / "ppo_epochs" / "epochs3_20M"


def log_std(checkpoint: Path) -> list[float]:
    """The policy's per-axis log standard deviation saved in an SB3 model.zip."""
    with zipfile.ZipFile(checkpoint) as z:
        state = torch.load(io.BytesIO(z.read("policy.pth")), map_location="cpu", weights_only=False)
    return [round(x, 2) for x in state["log_std"].tolist()]


def main() -> None:
    gains = []
    for v in (3, 5, 7):
        probe_dir = HERE / "probes_20M" / f"ent01_{v}ms"
        probe = json.loads((probe_dir / "eval.json").read_text())
        base = json.loads((BASELINE / f"eval_ep3lrs_{v}.json").read_text())
        gains.append(100 * (probe["success_rate"] - base["success_rate"]))
        print(f"{v} m/s at 20 M, evaluation forests: ent_coef 0.01 {100 * probe['success_rate']:.1f} % "
              f"at {probe['mean_vx']:.2f} m/s, baseline {100 * base['success_rate']:.1f} % at "
              f"{base['mean_vx']:.2f} m/s ({gains[-1]:+.1f})")
        for name, run in (("ent_coef 0.01", probe), ("baseline", base)):
            print(f"  failures cylinder / drone / map / time-out, {name}: "
                  + " / ".join(str(run["failures"][k]) for k in ("cylinder", "drone", "out_of_map", "time_out")))
        checkpoint = next((probe_dir / "checkpoint").glob("**/model.zip"))
        print(f"  log_std at 20 M: {log_std(checkpoint)}")
        ours = binned(read_curve(probe_dir / "curve.csv"))
        shipped = binned(shipped_curve(v))
        print("  training success [%]  decisions  ent_coef 0.01  shipped")
        for b in ours.index:
            print(f"  {b * 4:28d}-{b * 4 + 4:2d} M  {100 * ours[b]:13.1f}  {100 * shipped[b]:7.1f}")
    average = sum(gains) / 3
    rule = average >= 3 and min(gains) >= -5
    print(f"average difference {average:+.2f} points, worst {min(gains):+.1f}: "
          f"rule {'met' if rule else 'not met'} (at least +3 on average, no speed below -5)")


if __name__ == "__main__":
    main()
