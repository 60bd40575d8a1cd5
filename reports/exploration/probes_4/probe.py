"""Probe: the teacher@3 stage as params.yaml has it, with one learning-side change.

    python reports/exploration/probes_4/probe.py anneal /tmp/probes4/anneal
    python reports/exploration/probes_4/probe.py anneal_lowstd /tmp/probes4/anneal_lowstd

- ``anneal``: the learning rate decays linearly from 3e-4 to 0 over the 20 M decisions
  (CleanRL's default for continuous PPO; SB3 takes a schedule of the remaining progress).
- ``anneal_lowstd``: the same, and the initial log-std is -2.5 (sigma 0.08, +-1.2 m/s^2)
  instead of -1.5.

Writes curve.csv, record.json, policy/ and eval.json (the evaluate@3 forests and seed) there;
checkpoint/ is resumable and ``evaluate_checkpoint.py`` scores it while it trains.
"""

import dataclasses
import sys
from pathlib import Path

from common import train_and_score
from replicate.cli import set_threads
from replicate.config import load_params
from replicate.training.teacher import teacher_run

variant, out = sys.argv[1], Path(sys.argv[2])
params = load_params("params.yaml")
set_threads(1)
lr = params.teacher.learning_rate
decay = {"learning_rate": lambda remaining: lr * remaining}  # SB3: remaining goes 1 -> 0
changes = {"anneal": decay, "anneal_lowstd": {**decay, "log_std_init": -2.5}}[variant]
run = dataclasses.replace(teacher_run(params), **changes)
train_and_score(params, run, 3.0, out, f"probe4-{variant}")
