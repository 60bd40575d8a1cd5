"""Hand the held-noise run's checkpoint at 73 M decisions to teacher@v with a larger held noise.

    python reports/exploration/noise_raise/hand_over.py 5 CHECKPOINT_DIR

Run it in a clone with ``log_std_raise.patch`` applied (``teacher.log_std_init`` -1.0 instead of
main's -1.5). The checkpoint was written by main's teacher stage (``fixed_std/retraining/``,
commit 91da18a). The script checks that its fingerprint is main's stage's (these params with
main's -1.5), sets the held log std in ``model.zip`` to the clone's ``log_std_init`` (a resume
takes it from there, and ``log_std_fixed`` holds it), and copies the checkpoint into
``.checkpoints/teacher_<v>ms/`` under the clone's fingerprint.
"""

import io
import json
import shutil
import sys
import zipfile
from pathlib import Path
from types import SimpleNamespace

import torch

from replicate import paths
from replicate.cli import ppo_stage_fingerprint
from replicate.config import load_params

MAIN_LOG_STD = -1.5

speed, source = float(sys.argv[1]), Path(sys.argv[2])
params = load_params("params.yaml")
state = json.loads((source / "state.json").read_text())
main_section = SimpleNamespace(**{**vars(params.teacher), "log_std_init": MAIN_LOG_STD})
if state["fingerprint"] != ppo_stage_fingerprint(params, "teacher", speed, main_section):
    raise SystemExit(f"{source} is not main's teacher@{speed:g} with these params")

target = paths.checkpoint_dir("teacher", speed)
if target.exists():
    shutil.rmtree(target)
shutil.copytree(source, target)

# Rewrite policy.pth inside model.zip, every other member copied as it is.
model_zip = target / "model.zip"
with zipfile.ZipFile(source / "model.zip") as old, zipfile.ZipFile(model_zip, "w", zipfile.ZIP_DEFLATED) as new:
    for item in old.infolist():
        data = old.read(item.filename)
        if item.filename == "policy.pth":
            weights = torch.load(io.BytesIO(data), map_location="cpu")
            if not torch.allclose(weights["log_std"], torch.full_like(weights["log_std"], MAIN_LOG_STD)):
                raise SystemExit(f"{source}: log_std is {weights['log_std'].tolist()}, not {MAIN_LOG_STD}")
            weights["log_std"] = torch.full_like(weights["log_std"], params.teacher.log_std_init)
            buffer = io.BytesIO()
            torch.save(weights, buffer)
            data = buffer.getvalue()
        new.writestr(item, data)

state["fingerprint"] = ppo_stage_fingerprint(params, "teacher", speed, params.teacher)
(target / "state.json").write_text(json.dumps(state))
print(f"{target}: {state['interactions']:,} decisions from {source}, "
      f"log_std {MAIN_LOG_STD} -> {params.teacher.log_std_init}")
