"""Where and how drones of a shipped policy hit each other, over all 100 evaluation episodes.

    python reports/exploration/probes_3/drone_collisions.py data/models/teacher_3ms

Re-runs the evaluate stage's episodes (same forests and seed) keeping every trajectory, then
prints where along x the drone-drone collisions happen, how far apart in altitude the pair
was, and how the swarm's spread in y and z grows along the course.
"""

import sys

import numpy as np

from replicate import paths
from replicate.cli import set_threads
from replicate.config import load_params
from replicate.evaluation.evaluate import evaluate_policy
from replicate.policies import load_policy
from replicate.world.config import WorldConfig
from replicate.world.forest import Forests
from replicate.world.swarm import Outcome

set_threads(1)
params = load_params("params.yaml")
policy = load_policy(sys.argv[1])
forests = Forests.load(paths.forests_file("evaluation"))
config = WorldConfig(speed=policy.speed, length=forests.length, **policy.interface)
episodes = params.evaluate.episodes
result = evaluate_policy(policy, config, forests, episodes, seed=params.seed, keep=episodes,
                         progress=False)
t = result.trajectories
position, flying, outcome = t["position"], t["flying"], t["outcome"]
last = flying.sum(axis=0) - 1  # (episodes, drones): the last step each drone flew

hits_x, hits_dz, hits_dy = [], [], []
for e, i in zip(*np.nonzero(outcome == Outcome.DRONE)):
    p = position[last[e, i], e]
    others = [j for j in range(config.n_drones) if j != i]
    j = min(others, key=lambda k: np.linalg.norm(p[k] - p[i]))
    hits_x.append(p[i, 0])
    hits_dz.append(abs(p[j, 2] - p[i, 2]))
    hits_dy.append(abs(p[j, 1] - p[i, 1]))
hits_x, hits_dz, hits_dy = map(np.array, (hits_x, hits_dz, hits_dy))
print(f"{policy.kind} {policy.speed:g} m/s: {len(hits_x)} drones lost to drone-drone collisions "
      f"of {outcome.size}")
edges = np.arange(0, forests.length + 5, 5)
counts, _ = np.histogram(hits_x, edges)
print("x of the collision [m]: " + ", ".join(f"{lo:g}-{hi:g}: {c}" for lo, hi, c
                                            in zip(edges[:-1], edges[1:], counts)))
print(f"pair's |dz| at impact: median {np.median(hits_dz):.2f} m, |dy| median {np.median(hits_dy):.2f} m")

# Spread of the flying drones across y and z, by the swarm's mean x.
x_bins = np.arange(0, forests.length, 5)
spread = {b: ([], []) for b in x_bins}
for step in range(len(position)):
    for e in range(episodes):
        alive = flying[step, e]
        if alive.sum() < 2:
            continue
        p = position[step, e, alive]
        b = x_bins[np.searchsorted(x_bins, p[:, 0].mean(), side="right") - 1]
        spread[b][0].append(p[:, 1].std())
        spread[b][1].append(p[:, 2].std())
print("swarm spread by mean x [m]: x, std y, std z")
for b, (sy, sz) in spread.items():
    if sy:
        print(f"  {b:4.0f}  {np.mean(sy):.2f}  {np.mean(sz):.2f}")
