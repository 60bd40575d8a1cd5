"""How the teachers' actions differ, ReLU against Tanh: the share of action components at the
action box's edge and how much an action changes from one decision to the next, flying the teacher
alone (DAgger's beta^i = 1) in the training forests; and the 10th / 50th / 90th percentiles of the
unclipped mean's size per axis, how far past the clip the actor's mean goes.

Why: DAgger's imitation loss (Eq. 6) with a ReLU teacher is 1.5-3 times the Tanh teacher's.
Needs relu_teacher.patch's policies.py (a clone's src on PYTHONPATH) to load a ReLU teacher.

    PYTHONPATH=CLONE/src python reports/exploration/activation/teacher_actions.py 5 POLICY...
"""

import sys

import numpy as np
import torch

from replicate.policies import load_policy
from replicate.world.config import WorldConfig
from replicate.world.forest import Forests
from replicate.world.swarm import SwarmWorld

STEPS, N_ENVS = 250, 10  # DAgger's horizon; 10 swarms of 5 drones


def unclipped_mean(teacher, obs: np.ndarray) -> np.ndarray:
    """The actor's mean action before the clip (a plain MLP's, or ../mirror/one_pass/'s
    equivariant network's, which also sees the mirrored observations)."""
    x = torch.as_tensor(teacher.normalization(obs))
    with torch.no_grad():
        if isinstance(teacher.net, torch.nn.Sequential):
            return teacher.net(x).numpy()
        mirrored = torch.as_tensor(teacher.normalization(teacher.mirror(obs)))
        n = x.shape[-1]
        return teacher.net(x.reshape(-1, n), mirrored.reshape(-1, n)).reshape(x.shape[:-1] + (3,)).numpy()


speed = float(sys.argv[1])
forests = Forests.load("data/forests/train.npz")
for path in sys.argv[2:]:
    teacher = load_policy(path)
    config = WorldConfig(speed=speed, length=forests.length, **teacher.interface)
    world = SwarmWorld(config, forests, N_ENVS, seed=0, respawn=True)
    world.reset()
    actions, means, changes, previous = [], [], [], None
    for _ in range(STEPS):
        obs = world.teacher_observation()
        action = teacher.act(obs)
        means.append(unclipped_mean(teacher, obs))
        if previous is not None:
            changes.append(np.abs(action - previous))
        actions.append(action)
        result = world.step(action)
        done = result.terminated | result.truncated
        world.restart(done)
        previous = np.where(done[..., None], np.nan, action)  # no change across a restart
    a, d = np.stack(actions).reshape(-1, 3), np.stack(changes).reshape(-1, 3)
    mean_size = np.percentile(np.abs(np.stack(means).reshape(-1, 3)), [10, 50, 90], axis=0).round(2)
    print(f"{path} ({teacher.meta.get('activation', 'tanh')}): "
          f"at the edge (|a| > 0.99) x/y/z {np.round(100 * (np.abs(a) > 0.99).mean(0), 1)} %, "
          f"mean |a| {np.round(np.abs(a).mean(0), 3)}, "
          f"mean |a_t - a_t-1| {np.round(np.nanmean(d, 0), 3)}, "
          f"|unclipped mean| 10/50/90th percentiles x/y/z {mean_size.T.tolist()}")
