"""Probe: the teacher@v stage as params.yaml has it, with GAE's lambda per dt like the discount.

    python reports/exploration/gae_lambda/probe.py 7 /tmp/gae_lambda_7

Table I's lambda = 0.95, like its gamma = 0.99, belongs to a policy acting every dt; ours decides
every control_steps dt, and teacher_run raises gamma to control_steps but keeps lambda per
decision (gamma * lambda = 0.90 a decision, ~1 s of credit). Here lambda = 0.95^5 = 0.774 per
decision, the paper's ~0.2 s. Everything else, seed included, is the stage's. (Since the
branch gae-lambda-dt teacher_run does this itself; the probe still sets the same 0.774.)

Writes curve.csv, record.json, policy/ and eval.json there at the end of the budget;
checkpoint/ is resumable, and probes_4/evaluate_checkpoint.py scores copies of it while it trains.
"""

import dataclasses
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parents[1] / "probes_4"))
from common import train_and_score  # noqa: E402
from replicate.cli import set_threads  # noqa: E402
from replicate.config import load_params  # noqa: E402
from replicate.training.teacher import teacher_run  # noqa: E402

speed, out = float(sys.argv[1]), Path(sys.argv[2])
params = load_params("params.yaml")
set_threads(1)
lam = params.teacher.gae_lambda**params.control_steps
run = dataclasses.replace(teacher_run(params), gae_lambda=lam)
print(f"gae_lambda per decision: {lam:.4f}")
train_and_score(params, run, speed, out, f"gae-lambda-{lam:.4f}")
