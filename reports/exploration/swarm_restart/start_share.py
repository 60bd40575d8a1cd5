"""How much of a training world's experience is the cylinder-free start: fly a policy for 400
decisions in the teacher's VecEnv (50 swarms, full forests) with drones restarting alone
(SHARE 0, the pipeline) or swarms restarting together (SHARE 1), and count the decisions taken
at x < 5 m, where no cylinder stands, and the mean x of the drones.

    python reports/exploration/swarm_restart/start_share.py POLICY SPEED SHARE
"""

import sys

import numpy as np

from replicate import SwarmVecEnv, paths
from replicate.cli import _worlds, set_threads
from replicate.config import load_params
from replicate.policies import load_policy
from replicate.world.forest import Forests

set_threads(1)
policy, speed, share = load_policy(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3])
train_config, _ = _worlds(load_params("params.yaml"), speed)
env = SwarmVecEnv(train_config, Forests.load(paths.forests_file("train")), 50, "teacher", seed=1,
                  restart_together_share=share)
obs = env.reset()
start, x, ends = 0, 0.0, 0
for _ in range(400):
    obs, _, done, _ = env.step(policy.act(obs))
    position = env.world.position[..., 0]
    start += int((position < 5).sum())
    x += float(position.sum())
    ends += int(done.sum())
n = 400 * env.num_envs
print(f"share {share:g}: decisions at x < 5 m {100 * start / n:.1f} %, mean x {x / n:.1f} m, "
      f"episode ends (cut included) {ends}")
