"""Score a teacher checkpoint on the evaluate@v forests and print its policy's log-std.

    python reports/exploration/probes_4/evaluate_checkpoint.py 3 /tmp/probes4/anneal/checkpoint
    python reports/exploration/probes_4/evaluate_checkpoint.py 3 /tmp/probes4/ahead_3/checkpoint ahead

``ahead``: the checkpoint was trained with ``probe_ahead.py``'s o_obs, so score it with that.
"""

import json
import sys
from pathlib import Path

from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import VecNormalize

from common import score
from replicate import paths
from replicate.cli import _worlds, set_threads
from replicate.config import load_params
from replicate.envs.vec_env import SwarmVecEnv
from replicate.policies import from_sb3
from replicate.world.forest import Forests

set_threads(1)
speed, checkpoint = float(sys.argv[1]), Path(sys.argv[2])
if sys.argv[3:] == ["ahead"]:
    from probe_ahead import observe_ahead
    observe_ahead()
params = load_params("params.yaml")
train_config, eval_config = _worlds(params, speed)
state = json.loads((checkpoint / "state.json").read_text())
env = SwarmVecEnv(train_config, Forests.load(paths.forests_file("train")), 1)
venv = VecNormalize.load(str(checkpoint / "vecnormalize.pkl"), env)
model = PPO.load(checkpoint / "model.zip", env=venv, device="cpu")
policy = from_sb3(model, venv, {"kind": "teacher", "speed": speed, "stage": "probe",
                                "control_steps": params.control_steps, "observe_position": True})
metrics = score(params, policy, eval_config)
print(json.dumps({"interactions": state["interactions"], "wall_time_s": round(state["wall_time_s"]),
                  "log_std": [round(x, 2) for x in model.policy.log_std.tolist()],
                  "success_rate": metrics["success_rate"], "mean_vx": round(metrics["mean_vx"], 2),
                  "failures": metrics["failures"]}))
