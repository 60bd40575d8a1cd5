"""Training success of the [128, 128]-critic probes against the shipped teachers' own first 20 M
decisions, per 4 M decisions (``../activation/compare_curves.py``'s pooling).

    python reports/exploration/value_width/compare_probes.py     # from the repository root
"""

import sys
from pathlib import Path

HERE = Path(__file__).parent
sys.path.insert(0, str(HERE.parent / "activation"))
from compare_curves import binned, read_curve, shipped_curve  # noqa: E402

for v in (3, 5, 7):
    probe = binned(read_curve(HERE / "probes_20M" / f"vf128_{v}ms" / "curve.csv"))
    shipped = binned(shipped_curve(v))
    print(f"{v} m/s, training success [%]\n  decisions  critic [128, 128]  shipped [256, 256]")
    for b in probe.index:
        print(f"  {b * 4:2d}-{b * 4 + 4:2d} M  {100 * probe[b]:17.1f}  {100 * shipped[b]:18.1f}")
