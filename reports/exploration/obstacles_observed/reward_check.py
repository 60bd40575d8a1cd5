"""Does observing the ten closest cylinders change the reward? Eq. (4)'s r_obs sums over the
cylinders the world reports, so the probe's reward sums over ten instead of six; it only differs
where a 7th-10th closest cylinder's surface is within 0.5 m (``RewardWeights.obstacle_distance``).

Flies the same random actions through worlds with 6 and 10 observed cylinders (the training
forests, 7 m/s, the pipeline's 5-dt decisions) and prints the largest reward difference.

    python reports/exploration/obstacles_observed/reward_check.py
"""

import dataclasses

import numpy as np

from replicate import paths
from replicate.cli import _worlds
from replicate.config import load_params
from replicate.world.forest import Forests
from replicate.world.swarm import SwarmWorld

params = load_params("params.yaml")
config, _ = _worlds(params, 7.0)
forests = Forests.load(paths.forests_file("train"))
worlds = [SwarmWorld(dataclasses.replace(config, n_obstacles_observed=k), forests, 50, seed=0)
          for k in (6, 10)]
for w in worlds:
    w.reset()
rng = np.random.default_rng(0)
largest, flown = 0.0, 0
for _ in range(400):
    action = np.clip(rng.normal([0.3, 0, 0], 0.5, (50, 5, 3)), -1, 1)
    six, ten = (w.step(action) for w in worlds)
    assert (six.outcome == ten.outcome).all()
    largest = max(largest, float(np.abs(six.reward - ten.reward).max()))
    flown += int(worlds[0].alive.sum())
    for w, r in zip(worlds, (six, ten)):
        w.restart(r.terminated | r.truncated)
print(f"{flown} drone-decisions: largest reward difference {largest:g}; "
      f"observation sizes {[w.teacher_observation().shape[-1] for w in worlds]}")
