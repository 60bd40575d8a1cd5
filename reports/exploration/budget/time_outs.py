"""Where and how a policy's drones run out of time, over the evaluate stage's 100 episodes.

    python reports/exploration/budget/time_outs.py data/models/teacher_3ms

Re-flies the evaluation episodes (same forests and seed) and, for every drone that times out
(still flying at the episode's limit, 2 x course / v_ref), reports how far it got, how fast it
moved over its last 5 s, how near the closest cylinder was, and when it stopped making progress.
"""

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parents[1] / "probes_4"))
from common import refly_evaluation  # noqa: E402
from replicate.world.swarm import Outcome  # noqa: E402

params, policy, config, world = refly_evaluation(sys.argv[1])
episodes = params.evaluate.episodes
decision_s = config.dt * config.control_steps

positions = []  # per decision, every drone's position
timed_out = []
while world.alive.any():
    positions.append(world.position.copy())
    result = world.step(policy.act(world.observation(policy.kind)))
    timed_out += [(e, i) for e, i in zip(*np.nonzero(result.outcome == Outcome.TIME_OUT))]
positions = np.array(positions)  # (decisions, episodes, drones, 3)

print(f"{policy.kind} {policy.speed:g} m/s: {len(timed_out)} drones timed out of "
      f"{episodes * config.n_drones}, in {len({e for e, _ in timed_out})} episodes "
      f"(limit {config.max_steps * config.dt:.0f} s for {config.length:g} m)")
if not timed_out:
    sys.exit()
last_5s = round(5 / decision_s)
rows = []
for e, i in timed_out:
    path = positions[:, e, i]
    x = path[:, 0]
    # the decision after which the drone never got more than 1 m further along x
    stuck = int(np.argmax(x >= x.max() - 1.0))
    speed_5s = np.linalg.norm(path[-1] - path[-last_5s]) / 5
    gap = np.hypot(*(world.centers[e] - path[-1, :2]).T) - world.radii[e]
    rows.append((x[-1], speed_5s, gap.min(), stuck * decision_s, path[-1, 2]))
x_end, speed_5s, gap, stuck_s, z_end = map(np.array, zip(*rows))
quantiles = lambda a: " / ".join(f"{q:.2f}" for q in np.quantile(a, [0.1, 0.5, 0.9]))
print(f"x at the limit (10 / 50 / 90 %): {quantiles(x_end)} m")
print(f"mean speed over the last 5 s: {quantiles(speed_5s)} m/s")
print(f"nearest cylinder surface at the limit: {quantiles(gap)} m")
print(f"time of the last 1 m of progress along x: {quantiles(stuck_s)} s")
print(f"altitude at the limit: {quantiles(z_end)} m")
print(f"in the obstacle zone (x > {config.obstacle_start:g} m): {(x_end > config.obstacle_start).mean():.0%}; "
      f"within 1 m of a cylinder: {(gap < 1).mean():.0%}")
