"""Would ten observed cylinders have shown the drones the cylinders they hit?

    PYTHONPATH=reports/exploration/probes_4 python reports/exploration/obstacles_observed/hit_rank.py data/models/teacher_7ms

Re-flies the evaluate stage's 100 episodes of a shipped teacher (same forests and seed) and, for
every drone lost to a cylinder, ranks the cylinder it hit among all cylinders by axis distance
(o_obs's order, 0 = nearest) from where the drone was 5 and 10 decisions (0.5 and 1 s) before
the decision it crashed in, the times ``../probes_4/cylinder_crashes.py`` uses.
"""

import sys

import numpy as np

from common import hit_cylinder, refly_evaluation
from replicate.world.swarm import Outcome

params, policy, config, world = refly_evaluation(sys.argv[1])
per_second = round(1 / (config.dt * config.control_steps))

positions = []  # per decision, before it
crashes = []
while world.alive.any():
    positions.append(world.position[..., :2].copy())
    result = world.step(policy.act(world.observation(policy.kind)))
    for e, i in zip(*np.nonzero(result.outcome == Outcome.CYLINDER)):
        crashes.append((len(positions) - 1, e, i, world.position[e, i, :2].copy()))


def rank(e: int, hit: int, p: np.ndarray) -> float:
    """Rank of cylinder ``hit`` by axis distance from ``p`` in episode ``e``'s forest (inf
    beyond the sensing range, where o_obs reports no cylinder)."""
    d = np.hypot(*(world.centers[e] - p).T)
    return float((d < d[hit]).sum()) if d[hit] <= config.sensing_range else np.inf


lags = {"0.5 s": per_second // 2, "1 s": per_second}
ranks = {name: [] for name in lags}
for step, e, i, p in crashes:
    hit = hit_cylinder(world, e, p)
    for name, lag in lags.items():
        ranks[name].append(rank(e, hit, positions[max(step - lag, 0)][e, i]))
print(f"{policy.kind} {policy.speed:g} m/s: {len(crashes)} drones lost to cylinders")
for name, r in ranks.items():
    r = np.array(r)
    print(f"{name} before: rank < 6 (observed) {np.mean(r < 6):.0%}, 6-9 {np.mean((r >= 6) & (r < 10)):.0%},"
          f" >= 10 or out of range {np.mean(r >= 10):.0%}; median rank {np.median(r):g}")
