"""Hand the held-noise run's checkpoint at 73 M decisions to the patched teacher@v stage.

    python reports/exploration/noise_anneal/hand_over.py 5 CHECKPOINT_DIR

Run it in a clone with ``log_std_decay.patch`` applied. The checkpoint was written by main's
teacher stage (``fixed_std/retraining/``, commit 91da18a); the patch adds only
``teacher.log_std_decay``, which acts over the last ``learning_rate_decay_timesteps`` decisions.
The script checks that the checkpoint's fingerprint is main's stage's (the patched params without
that key) and that it stops before the decay, so up to there the two runs are one; then it copies
the checkpoint into ``.checkpoints/teacher_<v>ms/`` under the patched stage's fingerprint.
"""

import json
import shutil
import sys
from pathlib import Path
from types import SimpleNamespace

from replicate import paths
from replicate.cli import ppo_stage_fingerprint
from replicate.config import load_params

speed, source = float(sys.argv[1]), Path(sys.argv[2])
params = load_params("params.yaml")
state = json.loads((source / "state.json").read_text())
main_section = SimpleNamespace(**{k: v for k, v in vars(params.teacher).items() if k != "log_std_decay"})
if state["fingerprint"] != ppo_stage_fingerprint(params, "teacher", speed, main_section):
    raise SystemExit(f"{source} is not main's teacher@{speed:g} with these params")
decay_starts = params.teacher.total_timesteps - params.teacher.learning_rate_decay_timesteps
if state["interactions"] > decay_starts:
    raise SystemExit(f"{source} is past the decay's start ({state['interactions']:,} decisions)")

target = paths.checkpoint_dir("teacher", speed)
if target.exists():
    shutil.rmtree(target)
shutil.copytree(source, target)
state["fingerprint"] = ppo_stage_fingerprint(params, "teacher", speed, params.teacher)
(target / "state.json").write_text(json.dumps(state))
print(f"{target}: {state['interactions']:,} decisions from {source}")
