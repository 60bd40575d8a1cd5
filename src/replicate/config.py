"""The pipeline's parameters (``params.yaml``), grouped by stage and validated before any compute.

Every field carries its allowed range; a missing, unknown, mistyped or out-of-range key stops
the stage with the key's dotted name and the range.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

import yaml


def spec(default: Any, low: float = -math.inf, high: float = math.inf, *, open_low: bool = False):
    """A dataclass field with an allowed range, checked by :class:`Section`."""
    if isinstance(default, list):
        return field(default_factory=lambda: list(default),
                     metadata={"range": (low, high, open_low)})
    return field(default=default, metadata={"range": (low, high, open_low)})


class Section:
    """Base of a params.yaml section: builds itself from a dict and checks every field."""

    _name = ""

    @classmethod
    def from_dict(cls, data: dict | None, name: str):
        data = dict(data or {})
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(data) - known)
        if unknown:
            raise ValueError(f"{name}: unknown key(s) {unknown}; allowed: {sorted(known)}")
        obj = cls(**data)
        obj._check(name)
        return obj

    def _check(self, name: str) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            key = f"{name}.{f.name}" if name else f.name
            low, high, open_low = f.metadata.get("range", (-math.inf, math.inf, False))
            values = value if isinstance(value, list) else [value]
            if isinstance(value, list) and not value:
                raise ValueError(f"{key} must be a non-empty list")
            if isinstance(f.default, bool):
                if not isinstance(value, bool):
                    raise ValueError(f"{key} must be true or false, got {value!r}")
                continue
            for v in values:
                if isinstance(v, bool) or not isinstance(v, (int, float)):
                    raise ValueError(f"{key} must be a number in {_interval(low, high, open_low)}, "
                                     f"got {v!r}")
                if f.type in ("int", "list[int]") and not float(v).is_integer():
                    raise ValueError(f"{key} must be a whole number, got {v!r}")
                bad_low = v <= low if open_low else v < low
                if math.isnan(v) or bad_low or v > high:
                    raise ValueError(f"{key} must be in {_interval(low, high, open_low)}, got {v!r}")


def _interval(low: float, high: float, open_low: bool) -> str:
    return f"{'(' if open_low else '['}{low:g}, {high:g}]"


@dataclass
class ForestParams(Section):
    """Stage ``forests``."""

    n_train: int = spec(100, 1)
    """training configurations (Sec. II-B: 100)"""
    n_validation: int = spec(20, 1)
    """validation forests, for DAgger's 'best on validation'"""
    n_evaluation: int = spec(100, 1)
    """evaluation forests (Sec. III: 100 experiments)"""
    train_length: float = spec(80.0, 10, open_low=True)
    """training map length, m"""
    eval_length: float = spec(45.0, 10, open_low=True)
    """validation and evaluation map length, m"""
    density: float = spec(0.04, 0, open_low=True)
    """cylinders per m^2 (pinned; the paper is silent)"""


@dataclass
class TeacherParams(Section):
    """Stage ``teacher@speed``: PPO on privileged observations (Table I)."""

    total_timesteps: int = spec(20_000_000, 1)
    """drone interactions to train for"""
    n_envs: int = spec(50, 1)
    """parallel forests, 5 drones each"""
    n_steps: int = spec(500, 1)
    """rollout length per drone (Table I)"""
    batch_size: int = spec(50_000, 1)
    """PPO minibatch (Table I)"""
    n_epochs: int = spec(5, 1)
    """PPO epochs per rollout (not in Table I)"""
    learning_rate: float = spec(3e-4, 0, open_low=True)
    """Adam step size (Table I), held after the settling phase"""
    learning_rate_start: float = spec(3e-4, 0, open_low=True)
    """Adam step size at the first decision; moves linearly to learning_rate"""
    learning_rate_settle_timesteps: int = spec(0, 0)
    """decisions over which the step size moves to learning_rate (0: constant learning_rate);
    at most total_timesteps"""
    learning_rate_decay_timesteps: int = spec(0, 0)
    """last decisions of the run over which the step size falls linearly to 0 (0: none); the
    settling and the decay together at most total_timesteps"""
    gamma: float = spec(0.99, 0, 1)
    """discount per dt (Table I); a decision held control_steps x dt is discounted by
    gamma^control_steps, which keeps Table I's 2 s horizon"""
    gae_lambda: float = spec(0.95, 0, 1)
    """GAE lambda per dt (Table I); a decision held control_steps x dt uses
    gae_lambda^control_steps, as the discount does"""
    clip_range: float = spec(0.2, 0, open_low=True)
    """PPO clip (Table I)"""
    ent_coef: float = spec(0.0, 0)
    """entropy bonus (Table I)"""
    vf_coef: float = spec(0.5, 0)
    """value loss weight (Table I)"""
    net_arch: list[int] = spec([512, 512], 1)
    """policy and value MLPs (Table I)"""
    log_std_init: float = spec(0.0, -5, 2)
    """initial log std of the Gaussian policy (SB3's default 0)"""
    curriculum_timesteps: int = spec(0, 0)
    """decisions over which the training forests densify to the pinned density (0: none);
    at most total_timesteps"""
    curriculum_start: float = spec(0.0, 0, 1)
    """share of the cylinders present when the curriculum starts"""
    reward_clip: float = spec(10.0, 0, open_low=True)
    """normalised rewards are clipped to +-this; at SB3's 10, -1000 and -450 both clip to -10"""
    log_std_fixed: bool = False
    """hold the log std at log_std_init instead of learning it (Table I: learned)"""
    restart_together_share: float = spec(0.0, 0, 1)
    """share of the training swarms that restart as a whole (new forest, new start) once any
    drone ends, its other drones truncated; the rest restart drones one by one (0: all)"""
    checkpoint_every: int = spec(5, 1)
    """rollouts between checkpoints"""

    def _check(self, name: str) -> None:
        super()._check(name)
        if self.curriculum_timesteps > self.total_timesteps:
            raise ValueError(f"{name}.curriculum_timesteps must be in [0, {name}.total_timesteps = "
                             f"{self.total_timesteps:g}], got {self.curriculum_timesteps!r}")
        if self.learning_rate_settle_timesteps > self.total_timesteps:
            raise ValueError(f"{name}.learning_rate_settle_timesteps must be in [0, {name}.total_timesteps"
                             f" = {self.total_timesteps:g}], got {self.learning_rate_settle_timesteps!r}")
        room = self.total_timesteps - self.learning_rate_settle_timesteps
        if self.learning_rate_decay_timesteps > room:
            raise ValueError(f"{name}.learning_rate_decay_timesteps must be in [0, {name}.total_timesteps"
                             f" - {name}.learning_rate_settle_timesteps = {room:g}], got "
                             f"{self.learning_rate_decay_timesteps!r}")


@dataclass
class PretrainParams(Section):
    """Stage ``student_pretrain@speed``: PPO on student observations until forward flight."""

    max_timesteps: int = spec(1_000_000, 1)
    """interaction budget (Sec. III: about 1 M)"""
    n_envs: int = spec(50, 1)
    """parallel forests"""
    n_steps: int = spec(100, 1)
    """rollout length per drone"""
    batch_size: int = spec(5_000, 1)
    """PPO minibatch"""
    n_epochs: int = spec(5, 1)
    """PPO epochs per rollout"""
    learning_rate: float = spec(3e-4, 0, open_low=True)
    """Adam step size"""
    net_arch: list[int] = spec([2048, 2048], 1)
    """student policy MLP (Sec. II-C)"""
    value_arch: list[int] = spec([512, 512], 1)
    """value MLP, used only during pre-training"""
    log_std_init: float = spec(0.0, -5, 2)
    """initial log std of the Gaussian policy (SB3's default 0)"""
    forward_fraction: float = spec(0.8, 0, 1, open_low=True)
    """stop once the mean v_x over a rollout reaches this fraction of v_ref"""
    checkpoint_every: int = spec(5, 1)
    """rollouts between checkpoints"""


@dataclass
class DaggerParams(Section):
    """Stage ``dagger@speed``: Alg. 1."""

    iterations: int = spec(300, 1)
    """N in Alg. 1: 300 x 5 drones x 250 steps = 375,000 interactions"""
    n_envs: int = spec(1, 1)
    """swarms rolled out per iteration"""
    horizon: int = spec(250, 1)
    """T, steps per trajectory"""
    gradient_steps: int = spec(20, 1)
    """minibatch updates per iteration (bounded, whatever the dataset size)"""
    batch_size: int = spec(512, 1)
    """minibatch size"""
    learning_rate: float = spec(1e-4, 0, open_low=True)
    """Adam step size"""
    validate_every: int = spec(10, 1)
    """iterations between validations"""
    validation_episodes: int = spec(10, 1)
    """validation forests flown at each validation"""


@dataclass
class EvaluateParams(Section):
    """Stage ``evaluate@speed``."""

    episodes: int = spec(100, 1)
    """experiments, 5 drones each (Sec. III)"""
    trajectories: int = spec(5, 0)
    """episodes whose trajectories are kept for the figures"""


@dataclass
class DensityParams(Section):
    """Stage ``density@speed``: the shipped policies at other forest densities (no retraining)."""

    values: list[float] = spec([0.02, 0.03, 0.04, 0.05, 0.06], 0, open_low=True)
    """densities, cylinders per m^2"""
    episodes: int = spec(100, 1)
    """experiments per density"""


@dataclass
class Params:
    """All of params.yaml."""

    seed: int = 0
    """seed of forests, training and evaluation"""
    beta: float = 0.99
    """DAgger mixing coefficient (Alg. 1 line 6)"""
    speeds: list[float] = field(default_factory=lambda: [3.0, 5.0, 7.0])
    """target speeds, m/s"""
    threads: int = 2
    """torch threads"""
    control_steps: int = 5
    """physics steps (dt = 0.02 s) each policy action is held for: a 10 Hz policy"""
    forests: ForestParams = field(default_factory=ForestParams)
    teacher: TeacherParams = field(default_factory=TeacherParams)
    student_pretrain: PretrainParams = field(default_factory=PretrainParams)
    dagger: DaggerParams = field(default_factory=DaggerParams)
    evaluate: EvaluateParams = field(default_factory=EvaluateParams)
    density: DensityParams = field(default_factory=DensityParams)


SECTIONS = {"forests": ForestParams, "teacher": TeacherParams, "student_pretrain": PretrainParams,
            "dagger": DaggerParams, "evaluate": EvaluateParams, "density": DensityParams}


@dataclass
class _TopLevel(Section):
    seed: int = spec(0, 0)
    beta: float = spec(0.99, 0, 1)
    speeds: list[float] = spec([3.0, 5.0, 7.0], 0, open_low=True)
    threads: int = spec(2, 1, 256)
    control_steps: int = spec(5, 1, 50)


def load_params(path: str | Path = "params.yaml") -> Params:
    """Read and validate ``params.yaml``.

    :param path: the parameter file
    :return: the parameters
    :raises ValueError: naming the key and its allowed range
    """
    path = Path(path)
    if not path.exists():
        raise FileNotFoundError(f"{path} not found: run from the repository root")
    data = yaml.safe_load(path.read_text()) or {}
    top = {k: v for k, v in data.items() if k not in SECTIONS}
    top_level = _TopLevel.from_dict(top, "")
    sections = {name: cls.from_dict(data.get(name), name) for name, cls in SECTIONS.items()}
    return Params(seed=int(top_level.seed), beta=float(top_level.beta),
                  speeds=[float(s) for s in top_level.speeds], threads=int(top_level.threads),
                  control_steps=int(top_level.control_steps),
                  **sections)
