"""A student whose weights are the plain average of DAgger snapshots FIRST..LAST (every one kept).

    python reports/exploration/dagger_selection/average_snapshots.py OUT 210 300

Averages OUT/snapshots/iter_<i> for FIRST <= i <= LAST (the same pre-trained normalisation, so
the nets are interchangeable) and writes the policy folder OUT/averages/iter_<FIRST>-<LAST>,
which `replicate evaluate --policy` accepts.
"""

import sys
from pathlib import Path

import torch

from replicate.policies import load_policy

out, first, last = Path(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
folders = sorted(p for p in (out / "snapshots").glob("iter_*") if first <= int(p.name[5:]) <= last)
policies = [load_policy(p) for p in folders]
average = policies[0]
with torch.no_grad():
    for name, tensor in average.net.state_dict().items():
        tensor.copy_(torch.stack([p.net.state_dict()[name] for p in policies]).mean(0))
average.meta = {**average.meta, "averaged_snapshots": [p.name for p in folders]}
average.save(out / "averages" / f"iter_{first:03d}-{last:03d}")
print(f"averaged {len(folders)} snapshots: {folders[0].name} .. {folders[-1].name}")
