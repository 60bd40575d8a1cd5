"""Shipped policies: a folder with the actor's weights and its observation normalisation.

A policy folder holds ``meta.json`` (kind, speed, architecture, how it was trained),
``policy.pt`` (the state dict of a plain ``torch.nn.Sequential`` MLP giving the mean action)
and ``normalization.npz`` (the running mean and variance of the observations it was trained on).
Load any of them with :func:`load_policy` and call ``act(obs)``.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from torch import nn

from replicate.paths import atomic_folder


def build_mlp(in_dim: int, net_arch: list[int], out_dim: int = 3) -> nn.Sequential:
    """Tanh MLP with a linear head, the layout of SB3's MlpPolicy actor.

    :param in_dim: observation size
    :param net_arch: hidden layer widths
    :param out_dim: action size
    :return: the network
    """
    layers: list[nn.Module] = []
    for width in net_arch:
        layers += [nn.Linear(in_dim, width), nn.Tanh()]
        in_dim = width
    layers.append(nn.Linear(in_dim, out_dim))
    return nn.Sequential(*layers)


@dataclass
class Normalization:
    """SB3 VecNormalize's observation transform, frozen."""

    mean: np.ndarray
    """running mean of the observations"""
    var: np.ndarray
    """running variance"""
    clip: float = 10.0
    """normalised values are clipped to [-clip, clip]"""
    epsilon: float = 1e-8
    """added to the variance"""

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        return np.clip((obs - self.mean) / np.sqrt(self.var + self.epsilon),
                       -self.clip, self.clip).astype(np.float32)


@dataclass
class Policy:
    """A deterministic policy: normalise, run the MLP, clip to the action box."""

    net: nn.Sequential
    """observation -> mean action"""
    normalization: Normalization
    """observation transform"""
    meta: dict
    """kind ('teacher' or 'student'), speed, net_arch, training record"""

    @property
    def kind(self) -> str:
        return self.meta["kind"]

    @property
    def speed(self) -> float:
        return float(self.meta["speed"])

    @property
    def interface(self) -> dict:
        """The world settings the policy was trained under and must fly with (WorldConfig
        fields): its control rate and whether its o_quad holds the position."""
        return {"control_steps": int(self.meta.get("control_steps", 1)),
                "observe_position": bool(self.meta.get("observe_position", True))}

    def check_world(self, config) -> None:
        """Raise ``ValueError`` unless ``config`` matches :attr:`interface`."""
        for key, value in self.interface.items():
            if getattr(config, key) != value:
                raise ValueError(f"this {self.kind} policy was trained with {key}={value}, "
                                 f"the world has {key}={getattr(config, key)}")

    @torch.no_grad()
    def act(self, obs: np.ndarray) -> np.ndarray:
        """Actions in [-1, 1]^3 for a batch of raw observations.

        :param obs: (..., obs_dim) raw observations (teacher or student, as ``kind`` says)
        :return: (..., 3) actions
        """
        x = torch.as_tensor(self.normalization(obs))
        return self.net(x).clamp(-1.0, 1.0).numpy()

    def save(self, path: str | os.PathLike) -> None:
        """Write the folder atomically: an interrupted save leaves the old one or none.

        :param path: destination folder
        """
        with atomic_folder(path) as tmp:
            torch.save(self.net.state_dict(), tmp / "policy.pt")
            n = self.normalization
            np.savez(tmp / "normalization.npz", mean=n.mean, var=n.var, clip=n.clip,
                     epsilon=n.epsilon)
            (tmp / "meta.json").write_text(json.dumps(self.meta, indent=2) + "\n")


def load_policy(path: str | os.PathLike) -> Policy:
    """Load a policy folder written by :meth:`Policy.save`.

    :param path: the folder (e.g. ``data/models/teacher_3ms``)
    :return: the policy, on the CPU, in eval mode
    """
    path = Path(path)
    if not (path / "meta.json").exists():
        raise FileNotFoundError(f"{path} is not a policy folder (no meta.json)")
    meta = json.loads((path / "meta.json").read_text())
    net = build_mlp(meta["obs_dim"], meta["net_arch"])
    net.load_state_dict(torch.load(path / "policy.pt", map_location="cpu", weights_only=True))
    net.eval()
    with np.load(path / "normalization.npz") as d:
        normalization = Normalization(d["mean"], d["var"], float(d["clip"]), float(d["epsilon"]))
    return Policy(net, normalization, meta)


def from_sb3(model, vec_normalize, meta: dict) -> Policy:
    """The deterministic actor of an SB3 PPO MlpPolicy, with its VecNormalize statistics.

    :param model: a trained ``stable_baselines3.PPO`` (Tanh MlpPolicy)
    :param vec_normalize: the ``VecNormalize`` it trained under
    :param meta: kind, speed, ... (obs_dim and net_arch are filled in)
    :return: the policy, a CPU copy
    """
    actor = nn.Sequential(*model.policy.mlp_extractor.policy_net, model.policy.action_net)
    widths = [m.out_features for m in actor if isinstance(m, nn.Linear)][:-1]
    rms = vec_normalize.obs_rms
    net = build_mlp(int(rms.mean.shape[0]), widths)
    net.load_state_dict({k: v.detach().cpu() for k, v in actor.state_dict().items()})
    normalization = Normalization(rms.mean.copy(), rms.var.copy(), float(vec_normalize.clip_obs),
                                  float(vec_normalize.epsilon))
    return Policy(net, normalization, {**meta, "obs_dim": int(rms.mean.shape[0]),
                                       "net_arch": widths})
