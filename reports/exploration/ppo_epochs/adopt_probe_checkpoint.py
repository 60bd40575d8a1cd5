"""Hand a teacher probe's checkpoint to the teacher@v stage, so that the stage continues the run.

    python reports/exploration/ppo_epochs/adopt_probe_checkpoint.py 7 /work/run20/ep3lrs_7

Run it in a checkout whose ``params.yaml`` already holds the probe's overrides. The probe and the
stage build the same PPO run from the same seed; they differ only in the budget and in
``learning_rate_decay_timesteps``, and a decay over the stage's last N decisions leaves every step
size up to ``total_timesteps - N`` as the probe had it. The script checks that, then copies the
checkpoint into ``.checkpoints/teacher_<v>ms/`` under the stage's fingerprint; ``replicate teacher
--speed v`` then resumes from the probe's last decision.
"""

import dataclasses
import json
import shutil
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parents[1] / "probes_4"))
from common import parse  # noqa: E402

from replicate import paths
from replicate.cli import ppo_stage_fingerprint
from replicate.config import load_params
from replicate.training.ppo import learning_rate
from replicate.training.teacher import teacher_run

speed, probe = float(sys.argv[1]), Path(sys.argv[2])
params = load_params("params.yaml")
state = json.loads((probe / "checkpoint" / "state.json").read_text())
done = state["interactions"]
stage = teacher_run(params)
probe_run = dataclasses.replace(stage, total_timesteps=done, learning_rate_decay_timesteps=0)
# The probe's fingerprint is teacher-probe-<field=value-...>-<budget> (teacher_probe.py).
for item in state["fingerprint"].removeprefix("teacher-probe-").rsplit("-", 1)[0].split("-"):
    key, value = item.split("=")
    if key != "learning_rate_decay_timesteps" and getattr(stage, key) != parse(getattr(stage, key), value):
        raise SystemExit(f"params.yaml has {key} = {getattr(stage, key)}, the probe {value}")
if done > stage.total_timesteps - stage.learning_rate_decay_timesteps:
    raise SystemExit(f"the probe ran into the stage's decay: {done:,} decisions")
stage_rate, probe_rate = learning_rate(stage), learning_rate(probe_run)
for t in range(0, done, 250_000):  # the step size SB3 used at decision t, in both runs
    a = stage_rate(1 - t / stage.total_timesteps) if callable(stage_rate) else stage_rate
    b = probe_rate(1 - t / done) if callable(probe_rate) else probe_rate
    if abs(a - b) > 1e-12 * max(a, b):
        raise SystemExit(f"step sizes differ at {t:,} decisions: {a} against {b}")

fingerprint = ppo_stage_fingerprint(params, "teacher", speed, params.teacher)
target = paths.checkpoint_dir("teacher", speed)
if target.exists():
    shutil.rmtree(target)
shutil.copytree(probe / "checkpoint", target)
state["fingerprint"] = fingerprint
(target / "state.json").write_text(json.dumps(state))
print(f"{target}: {done:,} decisions from {probe}, fingerprint {fingerprint[:12]}")
