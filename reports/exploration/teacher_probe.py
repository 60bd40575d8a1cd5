"""Probe: the teacher@v stage as params.yaml has it for its first M decisions, with scalar PPORun
or WorldConfig fields overridden.

    python reports/exploration/teacher_probe.py 7 20000000 1 /tmp/lr_7 learning_rate=0.001
    python reports/exploration/teacher_probe.py 7 20000000 1 /tmp/mb_7 batch_size=3125
    python reports/exploration/teacher_probe.py 7 20000000 2 /tmp/lrs_7 learning_rate_start=0.001 \
        learning_rate=0.0003 learning_rate_settle_timesteps=10000000

The last makes the learning rate fall linearly from ``learning_rate_start`` to ``learning_rate``
over the first ``learning_rate_settle_timesteps`` decisions, then hold it (the stage's
``StepSizeSchedule``; the probes of ``learning_rate/`` ran it as ``learning_rate=0.001
lr_settle=0.0003 lr_settle_timesteps=10000000``, the same schedule written in this script before
the stage had it). ``learning_rate_decay_timesteps=N`` makes it fall linearly to 0 over the run's
last N decisions (``lr_anneal/``). A WorldConfig field overrides the training and the evaluation
world instead: ``n_obstacles_observed=10`` observes the ten closest cylinders
(``obstacles_observed/``). A list field takes comma-separated widths: ``value_arch=128,128``
(``value_width/``).

The learning rate (constant or settling) and the curriculum count decisions, so a run stopped at M
decisions is the stage's first M with only the overridden fields changed: compare it with the
shipped teacher's checkpoints (``net_width/teacher_<v>ms_256x256_<M>M.json``). Writes curve.csv,
record.json, policy/ and eval.json to the folder (resumable).
"""

import dataclasses
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent / "probes_4"))
from common import parse, train_and_score  # noqa: E402
from replicate.cli import set_threads  # noqa: E402
from replicate.config import load_params  # noqa: E402
from replicate.training.teacher import teacher_run  # noqa: E402
from replicate.world.config import WorldConfig  # noqa: E402


speed, budget, threads, out = float(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3]), Path(sys.argv[4])
params = load_params("params.yaml")
run = teacher_run(params)
overrides = dict(item.split("=") for item in sys.argv[5:])
tag = "-".join(f"{k}={v}" for k, v in overrides.items())

world_fields = {f.name for f in dataclasses.fields(WorldConfig)}
world = {k: parse(getattr(WorldConfig(), k), v) for k, v in overrides.items() if k in world_fields}
overrides = {k: parse(getattr(run, k), v) for k, v in overrides.items() if k not in world_fields}
run = dataclasses.replace(run, total_timesteps=budget, **overrides)
set_threads(threads)
train_and_score(params, run, speed, out, f"teacher-probe-{tag}-{budget}", world)
