"""How a shipped policy's drones hit cylinders, over the evaluate stage's 100 episodes.

    python reports/exploration/probes_4/cylinder_crashes.py data/models/teacher_3ms

Re-flies the evaluation episodes (same forests and seed) and, for every drone lost to a
cylinder, reports its speed at impact, whether the cylinder it hit was among the six in its
o_obs one decision and one second earlier, how hard it was steering in its last second, and
how crashes spread over forests and along x.
"""

import math
import sys

import numpy as np

from common import hit_cylinder, print_x_histogram, refly_evaluation
from replicate.world.swarm import Outcome

params, policy, config, world = refly_evaluation(sys.argv[1])
episodes = params.evaluate.episodes
per_second = round(1 / (config.dt * config.control_steps))

history = []  # per decision: the actions, and where the six observed cylinders stand
crashes = []
while world.alive.any():
    action = policy.act(world.observation(policy.kind))
    relative = world.obstacle_observation().reshape(episodes, config.n_drones, -1, 3)[..., :2]
    history.append((action, world.position[..., None, :2] + relative))
    result = world.step(action)
    for e, i in zip(*np.nonzero(result.outcome == Outcome.CYLINDER)):
        crashes.append((len(history) - 1, e, i, world.position[e, i].copy(),
                        world.velocity[e, i].copy()))

print(f"{policy.kind} {policy.speed:g} m/s: {len(crashes)} drones lost to cylinders of "
      f"{episodes * config.n_drones}")
speed, vy, in_six_now, in_six_1s, rank_now, steer, x_hit = [], [], [], [], [], [], []
per_episode = np.zeros(episodes, int)
for step, e, i, p, v in crashes:
    per_episode[e] += 1
    center = world.centers[e, hit_cylinder(world, e, p)]
    def observed(k):
        seen = history[max(k, 0)][1][e, i]
        d = np.hypot(*(seen - center).T)
        return d.min() < 1e-6, int(np.argmin(d))
    now, r = observed(step)
    in_six_now.append(now)
    rank_now.append(r if now else -1)
    in_six_1s.append(observed(step - per_second)[0])
    speed.append(np.linalg.norm(v))
    vy.append(abs(v[1]))
    actions = np.array([history[k][0][e, i] for k in range(max(0, step - per_second + 1), step + 1)])
    steer.append(np.abs(actions[:, 1]).max())
    x_hit.append(p[0])
speed, vy, steer, x_hit = map(np.array, (speed, vy, steer, x_hit))
print(f"speed at impact: median {np.median(speed):.2f} m/s (|v_y| {np.median(vy):.2f})")
print(f"hit cylinder among the observed six: at the last decision {np.mean(in_six_now):.0%}, "
      f"one second earlier {np.mean(in_six_1s):.0%}")
ranks = np.bincount([r for r in rank_now if r >= 0], minlength=6)
print("its slot (0 = nearest) at the last decision: " + ", ".join(map(str, ranks)))
print(f"max |a_y| command in the last second: median {np.median(steer):.2f}, "
      f"saturated (> 0.95) in {np.mean(steer > 0.95):.0%}")
n = config.n_drones
rate = len(crashes) / (episodes * n)
independent = [episodes * math.comb(n, k) * rate**k * (1 - rate) ** (n - k) for k in range(n + 1)]
print(f"episodes with 0, 1, ..., {n} drones lost to cylinders: "
      + ", ".join(map(str, np.bincount(per_episode, minlength=n + 1)))
      + "; if drones crashed independently: " + ", ".join(f"{x:.0f}" for x in independent))
print_x_histogram("x of the crash [m]", x_hit, config.length)
