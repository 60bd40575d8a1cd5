"""Where a shipped policy's drones leave the map, over the evaluate stage's 100 episodes.

    python reports/exploration/probes_4/map_exits.py data/models/student_3ms

Re-flies the evaluation episodes (same forests and seed) and, for every drone that leaves the
map box, reports which face it crossed, where along x, when, and how fast it was moving.
"""

import sys
from collections import Counter

import numpy as np

from common import refly_evaluation
from replicate.world.swarm import Outcome

params, policy, config, world = refly_evaluation(sys.argv[1])
episodes = params.evaluate.episodes
decision_s = config.dt * config.control_steps


def percentiles(values) -> str:
    """The 10th, 50th and 90th percentiles, as "a / b / c"."""
    return " / ".join(f"{q:.1f}" for q in np.percentile(values, [10, 50, 90]))


exits = []  # (face, episode, x, time, velocity), one per drone that left
decision = 0
while world.alive.any():
    result = world.step(policy.act(world.observation(policy.kind)))
    decision += 1
    for e, i in zip(*np.nonzero(result.outcome == Outcome.OUT_OF_MAP)):
        p, v = world.position[e, i], world.velocity[e, i]
        # the map box of SwarmWorld.step: x in [0, L], |y| <= width / 2, z in [0, height]
        faces = {"ground": p[2] < 0, "ceiling": p[2] > config.height, "back (x < 0)": p[0] < 0,
                 "side y < 0": p[1] < -config.width / 2, "side y > 0": p[1] > config.width / 2,
                 "x > L": p[0] > config.length}
        face = next((name for name, out in faces.items() if out), "?")
        exits.append((face, e, p[0], decision * decision_s, v.copy()))

print(f"{policy.kind} {policy.speed:g} m/s: {len(exits)} drones left the map of "
      f"{episodes * config.n_drones}, in {len({row[1] for row in exits})} episodes")
if exits:
    face, _, x, t, v = (np.array(column) for column in zip(*exits))
    print("faces: " + ", ".join(f"{name} {n}" for name, n in Counter(face.tolist()).most_common()))
    print(f"x at the exit (10 / 50 / 90 %): {percentiles(x)} m")
    print(f"time of the exit (10 / 50 / 90 %): {percentiles(t)} s")
    print(f"velocity at the exit, median: v_x {np.median(v[:, 0]):.2f}, |v_y| {np.median(abs(v[:, 1])):.2f}, "
          f"v_z {np.median(v[:, 2]):.2f} m/s")
