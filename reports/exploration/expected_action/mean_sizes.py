"""How far past the clip a teacher's mean command goes: percentiles of |mean| per axis, flying the
teacher alone (DAgger's beta^i = 1) in the training forests, 10 swarms x 250 decisions, seed 0.

    PYTHONPATH=CLONE/src python reports/exploration/expected_action/mean_sizes.py V POLICY
"""

import sys

import numpy as np
import torch

from replicate.policies import load_policy
from replicate.world.config import WorldConfig
from replicate.world.forest import Forests
from replicate.world.swarm import SwarmWorld

torch.set_num_threads(1)
speed, path = float(sys.argv[1]), sys.argv[2]
forests = Forests.load("data/forests/train.npz")
teacher = load_policy(path)
config = WorldConfig(speed=speed, length=forests.length, **teacher.interface)
world = SwarmWorld(config, forests, 10, seed=0, respawn=True)
world.reset()
means = []
for _ in range(250):
    obs = world.teacher_observation()
    with torch.no_grad():
        means.append(teacher.net(torch.as_tensor(teacher.normalization(obs))).numpy().reshape(-1, 3))
    result = world.step(teacher.act(obs))
    world.restart(result.terminated | result.truncated)
q = np.percentile(np.abs(np.concatenate(means)), [10, 50, 90], axis=0).round(2)
print(f"{path}: |mean| 10/50/90th percentiles x {q[:, 0]} y {q[:, 1]} z {q[:, 2]}, "
      f"action_std {np.round(teacher.meta.get('action_std', []), 2)}")
