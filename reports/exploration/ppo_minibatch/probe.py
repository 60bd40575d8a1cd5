"""Probe: the teacher@v stage as params.yaml has it for its first M decisions, with PPO's
minibatch size changed.

    python reports/exploration/ppo_minibatch/probe.py 7 3125 20000000 1 /tmp/ppo_minibatch_7

Each rollout of 25,000 decisions gets n_epochs passes of minibatches (params.yaml: 6,250, four a
pass, 20 Adam steps a rollout). Halving the minibatch doubles the Adam steps for nearly the same
arithmetic, since an epoch still passes every sample through the MLPs once. The learning rate is
constant and the curriculum counts decisions, so a run stopped at M decisions is the stage's first
M with only the minibatch changed: compare it with the shipped teacher's checkpoints
(``../net_width/teacher_<v>ms_256x256_<M>M.json``). Writes curve.csv, record.json, policy/ and
eval.json to the folder (resumable).
"""

import dataclasses
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parents[1] / "probes_4"))
from common import train_and_score  # noqa: E402
from replicate.cli import set_threads  # noqa: E402
from replicate.config import load_params  # noqa: E402
from replicate.training.teacher import teacher_run  # noqa: E402

speed, batch, budget = float(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
threads, out = int(sys.argv[4]), Path(sys.argv[5])
params = load_params("params.yaml")
set_threads(threads)
run = dataclasses.replace(teacher_run(params), batch_size=batch, total_timesteps=budget)
train_and_score(params, run, speed, out, f"ppo-minibatch-{batch}-{budget}")
