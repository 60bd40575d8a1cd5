"""How far beyond the action bound [-1, 1] a shipped policy's mean action goes.

    python reports/exploration/action_saturation/saturation.py data/models/teacher_7ms

Re-flies the evaluate stage's episodes (same forests and seed) and reports, over every decision
of a flying drone and over the last second before each cylinder crash, how often the network's
unclipped mean action leaves [-1, 1] on some axis and by how much. SB3's Gaussian policy is
clipped only in the environment, so a mean beyond the bound is an action PPO's gradient can
keep pushing outwards without the flight changing.
"""

import sys

import numpy as np
import torch

sys.path.insert(0, "reports/exploration/probes_4")
from common import refly_evaluation  # noqa: E402
from replicate.world.swarm import Outcome  # noqa: E402

params, policy, config, world = refly_evaluation(sys.argv[1])
per_second = round(1 / (config.dt * config.control_steps))

raw_history, alive_history, crashes = [], [], []
while world.alive.any():
    obs = world.observation(policy.kind)
    with torch.no_grad():
        raw = policy.net(torch.as_tensor(policy.normalization(obs))).numpy()
    raw_history.append(raw)
    alive_history.append(world.alive.copy())
    result = world.step(np.clip(raw, -1.0, 1.0))
    for e, i in zip(*np.nonzero(result.outcome == Outcome.CYLINDER)):
        crashes.append((len(raw_history) - 1, e, i))

raw = np.stack(raw_history)              # (T, E, N, 3)
alive = np.stack(alive_history)          # (T, E, N)
flying = np.abs(raw[alive])              # (decisions, 3)
last_second = np.array([np.abs(raw[k, e, i]) for step, e, i in crashes
                        for k in range(max(0, step - per_second + 1), step + 1)])


def describe(name: str, a: np.ndarray) -> None:
    worst = a.max(axis=1)
    print(f"{name}: {len(a)} decisions; some axis beyond 1: {np.mean(worst > 1):.1%}, "
          f"beyond 1.5: {np.mean(worst > 1.5):.1%}, beyond 3: {np.mean(worst > 3):.1%}; "
          f"per axis x/y/z beyond 1: " + " / ".join(f"{np.mean(a[:, k] > 1):.1%}" for k in range(3))
          + f"; largest |mean| {a.max():.2f}")


print(f"{policy.kind} {policy.speed:g} m/s, {len(crashes)} cylinder crashes")
describe("all flying decisions", flying)
if len(last_second):
    describe("last second before a cylinder crash", last_second)
