"""Probe: teacher@v as params.yaml has it (constant learning rate), o_obs from cylinders ahead.

    python reports/exploration/probes_4/probe_ahead.py 3 /tmp/probes4/ahead_3

Sec. II-B's o_obs is the six cylinders closest to the drone in any direction; in a uniform
forest about half of them are behind it, where a drone flying forward cannot hit them. Here
o_obs is the six closest among those it could still hit moving forward (axis x > drone x -
r - drone radius), so it reaches farther ahead. r_obs (Eq. 5) keeps the paper's six closest.

Writes curve.csv, record.json, policy/ and eval.json (the evaluate@v forests and seed, with the
same o_obs) there.
"""

import sys
from pathlib import Path

import numpy as np

import replicate.world.swarm as swarm
from common import train_and_score
from replicate.cli import set_threads
from replicate.config import load_params
from replicate.training.teacher import teacher_run
from replicate.world.proximity import query_cylinders

CANDIDATES = 3  # look among the 3 k closest for the k ahead


def query_ahead(start, end, centers, radii, drone_radius, k, sensing_range):
    hit, relative, radius, surface = query_cylinders(start, end, centers, radii, drone_radius,
                                                     CANDIDATES * k, sensing_range)
    ahead = relative[..., 0] > -(radius + drone_radius)
    order = np.argsort(~ahead, axis=-1, kind="stable")[..., :k]  # ahead first, nearest first
    relative = np.take_along_axis(relative, order[..., None], axis=-2)
    radius = np.take_along_axis(radius, order, axis=-1)
    behind = ~np.take_along_axis(ahead, order, axis=-1)
    relative[behind], radius[behind] = sensing_range, 0.0  # fewer than k ahead: "missing"
    return hit, relative, radius, surface[..., :k]


def observe_ahead() -> None:
    """Give every SwarmWorld of this process the o_obs of cylinders ahead."""
    swarm.query_cylinders = query_ahead


if __name__ == "__main__":
    observe_ahead()
    speed, out = float(sys.argv[1]), Path(sys.argv[2])
    params = load_params("params.yaml")
    set_threads(1)
    train_and_score(params, teacher_run(params), speed, out, f"probe4-ahead-{speed:g}")
