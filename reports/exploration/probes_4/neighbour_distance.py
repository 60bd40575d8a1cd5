"""How close a policy's drones fly to each other in training and in evaluation.

    python reports/exploration/probes_4/neighbour_distance.py data/models/teacher_7ms

Flies the policy in the teacher stage's world (80 m course, crashed drones restart at the start
line, 50 swarms for 2,000 decisions) and in the evaluate stage's episodes (45 m, crashed drones
leave), and reports, over every decision of every flying drone, the distance to its nearest
flying neighbour. Drone–drone collisions in evaluation happen early, while the swarm still flies
as the five-drone line it started in; if training rarely has drones that close, the teacher has
had little practice at it.
"""

import sys

import numpy as np

from common import nearest_neighbour, refly_evaluation
from replicate import paths
from replicate.cli import _worlds
from replicate.world.forest import Forests
from replicate.world.swarm import SwarmWorld


def nearest_flying_neighbour(world: SwarmWorld) -> np.ndarray:
    """Per flying drone: the distance to its nearest flying neighbour (inf if it flies alone),
    and its x."""
    distance, _ = nearest_neighbour(world.position, world.alive)
    return np.stack([distance[world.alive], world.position[..., 0][world.alive]], axis=1)


def summarise(name: str, rows: np.ndarray) -> None:
    distances, x = rows.T
    q = np.percentile(distances[np.isfinite(distances)], [10, 50, 90])
    print(f"{name}: nearest flying neighbour (10 / 50 / 90 %) " + " / ".join(f"{v:.2f}" for v in q)
          + " m; within 1 / 2 / 3 m: " + " / ".join(f"{np.mean(distances < r):.1%}" for r in (1, 2, 3))
          + f"; alone {np.mean(~np.isfinite(distances)):.1%}; x < 5 m (no cylinders) {np.mean(x < 5):.1%}"
          + f"; within 1 m where x > 5 m: {np.mean(distances[x > 5] < 1):.1%}")


params, policy, eval_config, world = refly_evaluation(sys.argv[1])
distances = []
while world.alive.any():
    distances.append(nearest_flying_neighbour(world))
    world.step(policy.act(world.observation(policy.kind)))
summarise("evaluation", np.concatenate(distances))

train_config, _ = _worlds(params, policy.speed)
train = SwarmWorld(train_config, Forests.load(paths.forests_file("train")), 50, seed=0, respawn=True)
train.reset()
distances = []
for _ in range(2000):
    distances.append(nearest_flying_neighbour(train))
    result = train.step(policy.act(train.observation(policy.kind)))
    train.restart(result.terminated | result.truncated)
summarise("training world", np.concatenate(distances))
