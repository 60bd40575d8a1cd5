"""How far the k-th closest cylinder is, and how many of the six closest are behind the drone.

    python reports/exploration/obstacles_observed/neighbour_distance.py

20 random points per evaluation forest, in its middle (10 <= x <= 35 m, |y| <= 5 m).
"""

import numpy as np

from replicate import paths
from replicate.world.forest import Forests

forests = Forests.load(paths.forests_file("evaluation"))
rng = np.random.default_rng(0)
sixth, tenth, behind = [], [], []
for centers in forests.centers:
    for _ in range(20):
        p = np.array([rng.uniform(10, 35), rng.uniform(-5, 5)])
        d = np.hypot(*(centers - p).T)
        order = np.argsort(d)
        sixth.append(d[order[5]])
        tenth.append(d[order[9]])
        behind.append(np.mean(centers[order[:6], 0] < p[0]))
print(f"{len(sixth)} points: the 6th closest axis at {np.mean(sixth):.2f} m, the 10th at "
      f"{np.mean(tenth):.2f} m; {np.mean(behind):.0%} of the six closest are behind (smaller x)")
