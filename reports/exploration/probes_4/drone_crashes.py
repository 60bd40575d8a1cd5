"""Where and when a shipped policy's drones collide with each other, over the evaluate stage's
100 episodes.

    python reports/exploration/probes_4/drone_crashes.py data/models/teacher_7ms

Re-flies the evaluation episodes (same forests and seed) and, for every drone lost to another
drone, reports where along x and when it happened, the closing speed of pairs that end in the same
step, and the nearest cylinder's surface at that moment (a drone dodging a cylinder into a
neighbour). With five drones every other drone is among the four in o_swarm.
"""

import sys

import numpy as np

from common import print_x_histogram, refly_evaluation
from replicate.world.swarm import Outcome

params, policy, config, world = refly_evaluation(sys.argv[1])
episodes, n = params.evaluate.episodes, config.n_drones
decision_dt = config.dt * config.control_steps

crashes = []  # (decision, episode, drone, position, velocity)
step = 0
while world.alive.any():
    result = world.step(policy.act(world.observation(policy.kind)))
    for e, i in zip(*np.nonzero(result.outcome == Outcome.DRONE)):
        crashes.append((step, e, i, world.position[e, i].copy(), world.velocity[e, i].copy()))
    step += 1

print(f"{policy.kind} {policy.speed:g} m/s: {len(crashes)} drones lost to other drones of "
      f"{episodes * n}, in {len({e for _, e, _, _, _ in crashes})} episodes")
x = np.array([p[0] for _, _, _, p, _ in crashes])
t = np.array([s * decision_dt for s, _, _, _, _ in crashes])
velocity = {(s, e, i): v for s, e, i, _, v in crashes}
closing, gap_cyl = [], []
for s, e, i, p, v in crashes:
    others = [j for j in range(n) if j != i]
    d = np.linalg.norm(world.position[e, others] - p, axis=1)
    partner = others[int(np.argmin(d))]
    vp = velocity.get((s, e, partner))
    if vp is not None:  # both ended in this step: the pair's closing speed
        closing.append(np.linalg.norm(v - vp))
    gap_cyl.append((np.hypot(*(world.centers[e] - p[:2]).T) - world.radii[e]).min())
for name, values in (("x of the collision [m]", x), ("time of the collision [s]", t),
                     ("nearest cylinder surface [m]", np.array(gap_cyl))):
    q = np.percentile(values, [10, 50, 90]) if len(values) else [np.nan] * 3
    print(f"{name} (10 / 50 / 90 %): " + " / ".join(f"{v:.2f}" for v in q))
if closing:
    print(f"closing speed of pairs ending together: median {np.median(closing):.2f} m/s "
          f"({len(closing)} drones)")
print_x_histogram("x of the collision [m]", x, config.length)
