"""Simple statistics of Table II's 100 evaluation forests against two fresh draws (seeds 1001, 1002).

Run from the repository root: python reports/exploration/eval_seed/forest_stats.py
"""
import numpy as np

from replicate.world.config import WorldConfig
from replicate.world.forest import Forests, Stream, generate_forests

table = Forests.load("data/forests/evaluation.npz")
config = WorldConfig(speed=5.0, length=table.length)
sets = {"table (evaluation.npz)": table}
sets.update({f"fresh, seed {s}": generate_forests(config, 100, s, Stream.EVALUATION)
             for s in (1001, 1002)})
print("forests | mean radius [m] | pairs per forest with surface gap < 0.5 m / < 1 m / < 0 (overlap)")
for name, forests in sets.items():
    c, r = forests.centers, forests.radii
    gap = np.linalg.norm(c[:, :, None] - c[:, None], axis=-1) - r[:, :, None] - r[:, None]
    i, j = np.triu_indices(c.shape[1], 1)
    gap = gap[:, i, j]
    print(f"{name} | {r.mean():.3f} | {np.mean((gap < 0.5).sum(1)):.2f} / "
          f"{np.mean((gap < 1).sum(1)):.2f} / {np.mean((gap < 0).sum(1)):.2f}")
