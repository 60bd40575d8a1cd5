"""PPO in the swarm VecEnv with learning curves, checkpoints and resume (teacher and pre-training)."""

from __future__ import annotations

import json
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.vec_env import VecMonitor, VecNormalize
from tqdm import tqdm

from replicate.envs.vec_env import SwarmVecEnv
from replicate.paths import atomic_folder
from replicate.policies import Policy, from_sb3
from replicate.world.config import WorldConfig
from replicate.world.forest import Forests

@dataclass
class PPORun:
    """One PPO training run."""

    name: str
    """stage name, e.g. 'teacher' or 'student_pretrain'"""
    observation: str
    """'teacher' or 'student'"""
    total_timesteps: int
    """interaction budget"""
    n_envs: int
    """parallel swarms"""
    n_steps: int
    """rollout length per drone"""
    batch_size: int
    """minibatch size"""
    n_epochs: int
    """epochs per rollout"""
    learning_rate: float
    """Adam step size (after the settling phase)"""
    net_arch: list[int]
    """policy MLP"""
    value_arch: list[int]
    """value MLP"""
    checkpoint_every: int
    """rollouts between checkpoints"""
    seed: int
    """seed of the resets and the network initialisation"""
    gamma: float = 0.99
    gae_lambda: float = 0.95
    clip_range: float = 0.2
    ent_coef: float = 0.0
    vf_coef: float = 0.5
    stop_mean_vx: float | None = None
    """stop early once a rollout's mean v_x reaches this (student pre-training)"""
    log_std_init: float = 0.0
    """initial log standard deviation of the Gaussian policy"""
    log_std_fixed: bool = False
    """hold the log standard deviation at log_std_init instead of learning it"""
    curriculum_timesteps: int = 0
    """interactions over which the forests densify from curriculum_start to the pinned
    density (0: no curriculum)"""
    curriculum_start: float = 0.0
    """density fraction at the start of the curriculum"""
    reward_clip: float = 10.0
    """VecNormalize clips normalised rewards to +-this (SB3's default 10)"""
    learning_rate_start: float | None = None
    """Adam step size at the first interaction (None: constant learning_rate)"""
    learning_rate_settle_timesteps: int = 0
    """interactions over which the step size moves linearly from learning_rate_start to
    learning_rate"""
    learning_rate_decay_timesteps: int = 0
    """last interactions of the run over which the step size falls linearly to 0 (0: none)"""
    restart_together_share: float = 0.0
    """share of the training swarms that restart as a whole once any of their drones ends"""
    extra_meta: dict = field(default_factory=dict)


@dataclass
class StepSizeSchedule:
    """Adam step size over a ``total``-interaction run (an SB3 schedule): linear from ``start``
    to ``rate`` over the first ``settle`` interactions, held, then linear to 0 over the last
    ``decay``."""

    start: float
    rate: float
    settle: int
    decay: int
    total: int

    def __call__(self, progress_remaining: float) -> float:
        # SB3 passes 1 - interactions / total, also when a run resumes (its total is the run's).
        done = (1.0 - progress_remaining) * self.total
        if done < self.settle:
            return self.start + (self.rate - self.start) * done / self.settle
        left = self.total - done
        if left < self.decay:
            return self.rate * max(left, 0.0) / self.decay
        return self.rate


def learning_rate(run: PPORun) -> float | StepSizeSchedule:
    """The step size SB3 is given: ``run.learning_rate``, or its schedule."""
    settle = run.learning_rate_settle_timesteps if run.learning_rate_start is not None else 0
    if settle <= 0 and run.learning_rate_decay_timesteps <= 0:
        return run.learning_rate
    start = run.learning_rate_start if settle > 0 else run.learning_rate
    return StepSizeSchedule(start, run.learning_rate, settle, run.learning_rate_decay_timesteps,
                            run.total_timesteps)


class _RolloutLog(BaseCallback):
    """Learning curve per rollout, checkpoints, the progress bar and the early-stopping test."""

    def __init__(self, run: PPORun, checkpoint: Path, fingerprint: str, curve: list[dict],
                 wall_time_before: float, progress: tqdm):
        super().__init__()
        self.run, self.checkpoint, self.fingerprint = run, checkpoint, fingerprint
        self.curve, self.progress = curve, progress
        self.wall_before, self.started = wall_time_before, time.monotonic()
        self.rollouts = 0
        self.stop = False
        self._reset_counts()

    def _reset_counts(self) -> None:
        self.outcomes: dict[str, int] = {}
        self.returns: list[float] = []
        self.vx_sum, self.vx_n = 0.0, 0

    def wall_time(self) -> float:
        return self.wall_before + time.monotonic() - self.started

    def _on_step(self) -> bool:
        for info in self.locals["infos"]:
            if "outcome" in info:
                self.outcomes[info["outcome"]] = self.outcomes.get(info["outcome"], 0) + 1
            if "episode" in info:
                self.returns.append(info["episode"]["r"])
        world = self.training_env.unwrapped.world
        self.vx_sum += float(world.velocity[..., 0].sum())
        self.vx_n += world.velocity[..., 0].size
        return not self.stop

    def density_fraction(self) -> float:
        """Curriculum: the share of each forest's cylinders present, ramping linearly to 1."""
        run = self.run
        if run.curriculum_timesteps <= 0:
            return 1.0
        progress = self.num_timesteps / run.curriculum_timesteps
        return min(1.0, run.curriculum_start + (1 - run.curriculum_start) * progress)

    def _on_training_start(self) -> None:
        self.training_env.unwrapped.world.density_fraction = self.density_fraction()

    def _on_rollout_end(self) -> None:
        self.training_env.unwrapped.world.density_fraction = self.density_fraction()
        episodes = sum(self.outcomes.values())
        rate = lambda k: self.outcomes.get(k, 0) / episodes if episodes else float("nan")
        row = {"interactions": self.num_timesteps, "wall_time_s": round(self.wall_time(), 1),
               "density_fraction": self.density_fraction(), "episodes": episodes, "success_rate": rate("GOAL"),
               "cylinder_rate": rate("CYLINDER"), "drone_rate": rate("DRONE"),
               "out_of_map_rate": rate("OUT_OF_MAP"), "time_out_rate": rate("TIME_OUT"),
               "mean_vx": self.vx_sum / max(self.vx_n, 1),
               "mean_return": float(np.mean(self.returns)) if self.returns else float("nan")}
        self.curve.append(row)
        self._reset_counts()
        self.rollouts += 1
        self.progress.update(self.num_timesteps - self.progress.n)
        self.progress.set_postfix(success=f"{row['success_rate']:.2f}", vx=f"{row['mean_vx']:.2f}")
        if self.run.stop_mean_vx is not None and row["mean_vx"] >= self.run.stop_mean_vx:
            self.stop = True
        if self.rollouts % self.run.checkpoint_every == 0 or self.stop:
            save_checkpoint(self.checkpoint, self.model, self.fingerprint, self.curve,
                            self.wall_time(), finished=self.stop)


def save_checkpoint(path: Path, model: PPO, fingerprint: str, curve: list[dict],
                    wall_time: float, finished: bool) -> None:
    """Write model, normalisation and curve to ``path`` atomically."""
    with atomic_folder(path) as tmp:
        model.save(tmp / "model.zip")
        model.get_env().save(str(tmp / "vecnormalize.pkl"))
        state = {"fingerprint": fingerprint, "interactions": int(model.num_timesteps),
                 "wall_time_s": wall_time, "finished": finished, "curve": curve}
        (tmp / "state.json").write_text(json.dumps(state))


def make_ppo(run: PPORun, env: SwarmVecEnv) -> PPO:
    """A fresh SB3 PPO with ``run``'s settings on ``env``, wrapped in VecMonitor and VecNormalize.

    :param run: the run's settings
    :param env: the swarm VecEnv to learn in
    :return: the untrained model; ``model.get_env()`` is the normalised VecEnv
    """
    venv = VecNormalize(VecMonitor(env), gamma=run.gamma, clip_reward=run.reward_clip)
    model = PPO(
        "MlpPolicy", venv, learning_rate=learning_rate(run), n_steps=run.n_steps,
        batch_size=run.batch_size, n_epochs=run.n_epochs, gamma=run.gamma,
        gae_lambda=run.gae_lambda, clip_range=run.clip_range, ent_coef=run.ent_coef,
        vf_coef=run.vf_coef, seed=run.seed, device="cpu",
        policy_kwargs={"net_arch": {"pi": run.net_arch, "vf": run.value_arch},
                       "log_std_init": run.log_std_init})
    model.policy.log_std.requires_grad_(not run.log_std_fixed)
    return model


def train_ppo(run: PPORun, config: WorldConfig, forests: Forests, checkpoint: Path,
              fingerprint: str) -> tuple[Policy, list[dict], dict]:
    """Train (or resume) PPO; return the deterministic actor, its curve and its record.

    :param run: the run's settings
    :param config: the world (speed included)
    :param forests: training forests
    :param checkpoint: folder of the resumable state
    :param fingerprint: identifies the settings but the budget; a checkpoint with another one,
        or with more interactions than ``run.total_timesteps``, is discarded
    :return: policy, learning curve rows, record (interactions, wall time, stop reason)
    """
    env = SwarmVecEnv(config, forests, run.n_envs, run.observation, seed=run.seed,
                      restart_together_share=run.restart_together_share)
    state = _read_state(checkpoint)
    if (state is not None and state["fingerprint"] == fingerprint
            and state["interactions"] <= run.total_timesteps):
        venv = VecNormalize.load(str(checkpoint / "vecnormalize.pkl"), VecMonitor(env))
        # The schedule is rebuilt for this run's total: a raised budget continues the run.
        model = PPO.load(checkpoint / "model.zip", env=venv, device="cpu",
                         learning_rate=learning_rate(run))
        model.policy.log_std.requires_grad_(not run.log_std_fixed)  # not saved in model.zip
        curve, wall_before = state["curve"], state["wall_time_s"]
        tqdm.write(f"{run.name}: resuming from {state['interactions']:,} interactions")
    else:
        model = make_ppo(run, env)
        venv = model.get_env()
        curve, wall_before, state = [], 0.0, None

    finished = state is not None and state["finished"]
    remaining = run.total_timesteps - model.num_timesteps
    with tqdm(total=run.total_timesteps, initial=model.num_timesteps, desc=run.name,
              unit="int", unit_scale=True, mininterval=5) as progress:
        log = _RolloutLog(run, checkpoint, fingerprint, curve, wall_before, progress)
        if remaining > 0 and not finished:
            model.learn(remaining, callback=log, reset_num_timesteps=False)
    wall_time = log.wall_time()
    reached = bool(run.stop_mean_vx is not None and curve
                   and curve[-1]["mean_vx"] >= run.stop_mean_vx)
    # "finished" means the forward-flight test stopped the run; a spent budget may be raised.
    save_checkpoint(checkpoint, model, fingerprint, curve, wall_time, finished=finished or reached)

    record = {"stage": run.name, "speed": config.speed, "interactions": int(model.num_timesteps),
              "wall_time_s": round(wall_time, 1), "torch_threads": torch.get_num_threads(),
              "stop_reason": "forward flight reached" if reached else "interaction budget"}
    meta = {"kind": run.observation, "speed": config.speed, "stage": run.name,
            "control_steps": config.control_steps, "observe_position": config.observe_position,
            **record, **run.extra_meta}
    return from_sb3(model, venv, meta), curve, record


def _read_state(checkpoint: Path) -> dict | None:
    try:
        return json.loads((checkpoint / "state.json").read_text())
    except (OSError, ValueError):
        return None
