"""Copy a teacher policy folder, adding its training checkpoint's action noise to meta.json as
``action_std`` (one per axis, exp(log_std)); with expected_action.patch's policies.py the copy
acts with the expected clipped command E[clip(a, -1, 1)] instead of clip(mean).

    python reports/exploration/expected_action/with_action_std.py TEACHER CHECKPOINT OUT
"""

import json
import shutil
import sys
from pathlib import Path

from stable_baselines3 import PPO

teacher, checkpoint, out = map(Path, sys.argv[1:4])
std = PPO.load(checkpoint / "model.zip", device="cpu").policy.log_std.exp().tolist()
shutil.rmtree(out, ignore_errors=True)
shutil.copytree(teacher, out)
meta = json.loads((out / "meta.json").read_text())
(out / "meta.json").write_text(json.dumps({**meta, "action_std": std}, indent=2) + "\n")
print(f"{out}: action_std {[round(s, 3) for s in std]}")
