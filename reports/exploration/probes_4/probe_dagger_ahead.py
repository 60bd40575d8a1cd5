"""Probe: DAgger@v as params.yaml has it, with a teacher from ``probe_ahead.py`` as the expert.

    python reports/exploration/probes_4/probe_dagger_ahead.py 5 /tmp/probes4/ahead_5

Starts from the shipped ``student_pretrain_<v>ms`` (pre-training needs no teacher), labels with
``<out>/policy`` (which observes the cylinders ahead; the student still sees only its camera),
and writes ``<out>/student`` and ``<out>/student_eval.json`` (the evaluate@v forests and seed).
"""

import sys
from pathlib import Path

from common import save_score
from probe_ahead import observe_ahead
from replicate import paths
from replicate.cli import _worlds, set_threads
from replicate.config import load_params
from replicate.policies import load_policy
from replicate.training.dagger import run_dagger
from replicate.world.forest import Forests

observe_ahead()
speed, out = float(sys.argv[1]), Path(sys.argv[2])
params = load_params("params.yaml")
set_threads(params.threads)
teacher = load_policy(out / "policy")
student = load_policy(paths.model_dir("student_pretrain", speed))
train_config, eval_config = _worlds(params, speed)
best, curve, record = run_dagger(
    teacher, student, params.dagger, params.beta, train_config,
    Forests.load(paths.forests_file("train")), eval_config,
    Forests.load(paths.forests_file("validation")), params.seed, out / "dagger_checkpoint",
    f"probe4-dagger-ahead-{speed:g}")
paths.write_csv(out / "dagger_curve.csv", curve)
paths.write_json(out / "dagger_record.json", record)
best.save(out / "student")
save_score(params, best, eval_config, out / "student_eval.json")
