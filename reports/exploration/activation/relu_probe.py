"""Probe: the teacher with ReLU hidden layers instead of SB3's default Tanh (the paper is silent).

Why: on these CPUs torch's tanh costs about as much as a third of a [256, 256] layer's matmul
(see README.md), so it is a sizeable share of a teacher's wall time. Runs ``../teacher_probe.py``
(same arguments, same overrides) with SB3's PPO and our policy MLP both built with ReLU:

    python reports/exploration/activation/relu_probe.py 7 20000000 1 OUT learning_rate_decay_timesteps=0

The saved ``OUT/policy`` is a ReLU MLP, which ``replicate evaluate`` (Tanh) cannot load; the probe
scores it itself (``OUT/eval.json``). Its checkpoint's fingerprint does not say ReLU: give it an OUT
of its own.
"""

import runpy
import sys
from pathlib import Path

from stable_baselines3 import PPO
from torch import nn

from replicate import policies
from replicate.training import ppo


class ReluPPO(PPO):
    """SB3's PPO with ``activation_fn=nn.ReLU`` in its MlpPolicy (a resumed model keeps its own)."""

    def __init__(self, *args, policy_kwargs=None, **kwargs):
        super().__init__(*args, policy_kwargs={**(policy_kwargs or {}), "activation_fn": nn.ReLU},
                         **kwargs)


tanh_mlp = policies.build_mlp


def build_relu_mlp(*args, **kwargs) -> nn.Sequential:
    """``policies.build_mlp`` with each Tanh a ReLU: the deterministic actor of a ReluPPO."""
    return nn.Sequential(*(nn.ReLU() if isinstance(m, nn.Tanh) else m for m in tanh_mlp(*args, **kwargs)))


ppo.PPO = ReluPPO
policies.build_mlp = build_relu_mlp
sys.argv = [str(Path(__file__).parent.parent / "teacher_probe.py"), *sys.argv[1:]]
runpy.run_path(sys.argv[0], run_name="__main__")
