"""Probe: the teacher@v stage as params.yaml has it for its first M decisions, with PPORun fields
overridden.

    python reports/exploration/teacher_probe.py 7 20000000 1 /tmp/lr_7 learning_rate=0.001
    python reports/exploration/teacher_probe.py 7 20000000 1 /tmp/mb_7 batch_size=3125

The learning rate is constant and the curriculum counts decisions, so a run stopped at M
decisions is the stage's first M with only the overridden fields changed: compare it with the
shipped teacher's checkpoints (``net_width/teacher_<v>ms_256x256_<M>M.json``). Writes curve.csv,
record.json, policy/ and eval.json to the folder (resumable).
"""

import dataclasses
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent / "probes_4"))
from common import train_and_score  # noqa: E402
from replicate.cli import set_threads  # noqa: E402
from replicate.config import load_params  # noqa: E402
from replicate.training.teacher import teacher_run  # noqa: E402

speed, budget, threads, out = float(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3]), Path(sys.argv[4])
params = load_params("params.yaml")
run = teacher_run(params)
overrides = {}
for item in sys.argv[5:]:
    name, value = item.split("=")
    overrides[name] = type(getattr(run, name))(value)  # PPORun's field types: int or float
set_threads(threads)
run = dataclasses.replace(run, total_timesteps=budget, **overrides)
tag = "-".join(f"{k}={v}" for k, v in overrides.items())
train_and_score(params, run, speed, out, f"teacher-probe-{tag}-{budget}")
