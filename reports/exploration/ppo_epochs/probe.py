"""Probe: the teacher@v stage as params.yaml has it for its first M decisions, with n_epochs changed.

    python reports/exploration/ppo_epochs/probe.py 7 10 10000000 /tmp/ppo_epochs_7

Each rollout of 25,000 decisions gets n_epochs passes of minibatches of 6,250 (Table I does not
give the count; params.yaml has 5). More passes give more Adam steps per sample, at the cost of a
slower update: a lead only if success per decision rises faster than throughput falls. The
learning rate is constant and the curriculum counts interactions, so a run stopped at M
decisions is the stage's first M with only n_epochs changed; compare it with the shipped
settings at 10 M (``../gae_lambda/``, 37.0 % at 7 m/s, the same settings as teacher@7 now).
Runs on 2 threads; writes curve.csv, record.json, policy/ and eval.json to the folder (resumable).
"""

import dataclasses
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parents[1] / "probes_4"))
from common import train_and_score  # noqa: E402
from replicate.cli import set_threads  # noqa: E402
from replicate.config import load_params  # noqa: E402
from replicate.training.teacher import teacher_run  # noqa: E402

speed, epochs, budget, out = float(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3]), Path(sys.argv[4])
params = load_params("params.yaml")
set_threads(2)
run = dataclasses.replace(teacher_run(params), n_epochs=epochs, total_timesteps=budget)
train_and_score(params, run, speed, out, f"ppo-epochs-{epochs}-{budget}")
