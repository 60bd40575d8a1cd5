"""Probe: the teacher@3 stage exactly as params.yaml has it, with o_swarm sorted nearest first.

The paper lists the other agents' relative positions (Sec. II-B) without an order; ours are in
drone-index order, so "the neighbour about to hit me" sits in a different slot for each drone.
The six obstacles are already nearest first. Usage (from the repository root):

    python reports/exploration/probes_3/probe.py /tmp/probes/sorted

Writes curve.csv, record.json, policy/ and eval.json (the evaluate@3 forests and seed) there.
"""

import json
import sys
from pathlib import Path

import numpy as np

import replicate.world.swarm as swarm
from replicate import paths
from replicate.cli import _worlds, set_threads
from replicate.config import load_params
from replicate.evaluation.evaluate import evaluate_policy
from replicate.training.teacher import train_teacher
from replicate.world.forest import Forests


def sorted_swarm_observation(self, envs=slice(None)):
    position = self.position[envs]
    rel = position[:, self.others] - position[:, :, None]  # (E, N, N-1, 3)
    order = np.argsort(np.linalg.norm(rel, axis=-1), axis=-1)
    rel = np.take_along_axis(rel, order[..., None], axis=2)
    return rel.reshape(len(position), self.n_drones, -1)


swarm.SwarmWorld.swarm_observation = sorted_swarm_observation

out = Path(sys.argv[1])
out.mkdir(parents=True, exist_ok=True)
params = load_params("params.yaml")
set_threads(params.threads)
train_config, eval_config = _worlds(params, 3.0)
forests = Forests.load(paths.forests_file("train"))
policy, curve, record = train_teacher(params, train_config, forests, out / "checkpoint", "probe-sorted")
paths.write_csv(out / "curve.csv", curve)
paths.write_json(out / "record.json", record)
policy.save(out / "policy")
result = evaluate_policy(policy, eval_config, Forests.load(paths.forests_file("evaluation")),
                         params.evaluate.episodes, seed=params.seed, progress=False)
paths.write_json(out / "eval.json", result.metrics())
print(json.dumps(result.metrics()))
