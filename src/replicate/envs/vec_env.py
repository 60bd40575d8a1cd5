"""A natively batched stable-baselines3 VecEnv: E forests × N drones, one sub-env per drone."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from stable_baselines3.common.vec_env.base_vec_env import VecEnv, VecEnvIndices

from replicate.world.config import WorldConfig
from replicate.world.forest import Forests
from replicate.world.swarm import Outcome, SwarmWorld, student_obs_dim, teacher_obs_dim

OBSERVATION_KINDS = ("teacher", "student")


def check_observation_kind(observation: str) -> None:
    """Raise ``ValueError`` unless ``observation`` is 'teacher' or 'student'."""
    if observation not in OBSERVATION_KINDS:
        raise ValueError(f"observation must be one of {OBSERVATION_KINDS}, got {observation!r}")


def observation_space(config: WorldConfig, observation: str) -> gym.spaces.Box:
    """The Box of one drone's teacher (42) or student (216) observation."""
    check_observation_kind(observation)
    dim = teacher_obs_dim(config) if observation == "teacher" else student_obs_dim(config)
    return gym.spaces.Box(-np.inf, np.inf, (dim,), np.float32)


ACTION_SPACE = gym.spaces.Box(-1.0, 1.0, (3,), np.float32)
"""world-frame acceleration command, scaled by the 15 m/s^2 limit"""


class SwarmVecEnv(VecEnv):
    """Sub-env ``e * N + i`` is drone ``i`` of swarm ``e``; drones respawn as their episodes end.

    Each step returns, for a drone whose episode ended, ``info["terminal_observation"]``,
    ``info["TimeLimit.truncated"]`` (True only when the swarm's time limit or restart cut it
    short) and ``info["outcome"]`` (an :class:`Outcome` name); the observation returned is then
    the one after the respawn, as SB3 expects. The first ``restart_together_share`` of the swarms
    restart as a whole once any of their drones ends (:meth:`SwarmWorld.restart`); their drones
    still flying end truncated (``TimeLimit.truncated``, no ``outcome``), so SB3 bootstraps their
    value.
    """

    def __init__(self, config: WorldConfig, forests: Forests, n_envs: int = 50,
                 observation: str = "teacher", seed: int | None = None,
                 restart_together_share: float = 0.0):
        """
        :param config: the world
        :param forests: the training forests to draw from
        :param n_envs: number of swarms (forests) stepped together
        :param observation: 'teacher' (privileged, 42) or 'student' (vision, 216)
        :param seed: seed of the resets
        :param restart_together_share: share of the swarms, in [0, 1], that restart as a whole
        """
        check_observation_kind(observation)
        if not 0.0 <= restart_together_share <= 1.0:
            raise ValueError("restart_together_share must be in [0, 1], "
                             f"got {restart_together_share!r}")
        self.world = SwarmWorld(config, forests, n_envs, seed=seed, respawn=True)
        self.together = np.arange(n_envs) < round(restart_together_share * n_envs)
        self.kind = observation
        self.config = config
        self.render_mode = None
        super().__init__(n_envs * config.n_drones, observation_space(config, observation),
                         ACTION_SPACE)
        self._actions: np.ndarray | None = None

    def reset(self) -> np.ndarray:
        if self._seeds[0] is not None:
            self.world.seed(self._seeds[0])
        self._reset_seeds()
        self.world.reset()
        self.reset_infos = [{} for _ in range(self.num_envs)]
        return self._observe()

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.asarray(actions, dtype=np.float64).reshape(
            self.world.n_envs, self.world.n_drones, 3)

    def step_wait(self):
        world = self.world
        result = world.step(self._actions)
        ended = result.terminated | result.truncated
        obs = self._observe()
        infos: list[dict[str, Any]] = [{} for _ in range(self.num_envs)]
        done = ended.reshape(-1)
        if done.any():
            cut = world.restart(ended, self.together).reshape(-1)
            done = done | cut
            outcome = result.outcome.reshape(-1)
            truncated = result.truncated.reshape(-1) | cut
            for k in np.flatnonzero(done):
                infos[k] = {"terminal_observation": obs[k].copy(),
                            "TimeLimit.truncated": bool(truncated[k])}
                if not cut[k]:
                    infos[k]["outcome"] = Outcome(outcome[k]).name
            # Only swarms with a respawned drone see anything new (o_swarm included).
            envs = np.flatnonzero(ended.any(axis=1))
            n = world.n_drones
            obs.reshape(world.n_envs, n, -1)[envs] = world.observation(self.kind, envs)
        return obs, result.reward.reshape(-1).astype(np.float32), done, infos

    def _observe(self) -> np.ndarray:
        return self.world.observation(self.kind).reshape(self.num_envs, -1)

    def close(self) -> None:
        pass

    # SB3's attribute plumbing: every sub-env shares this object's attributes.
    def get_attr(self, attr_name: str, indices: VecEnvIndices = None) -> list[Any]:
        return [getattr(self, attr_name) for _ in self._get_indices(indices)]

    def set_attr(self, attr_name: str, value: Any, indices: VecEnvIndices = None) -> None:
        setattr(self, attr_name, value)

    def env_method(self, method_name: str, *method_args, indices: VecEnvIndices = None,
                   **method_kwargs) -> list[Any]:
        method = getattr(self, method_name)
        return [method(*method_args, **method_kwargs) for _ in self._get_indices(indices)]

    def env_is_wrapped(self, wrapper_class, indices: VecEnvIndices = None) -> list[bool]:
        return [False for _ in self._get_indices(indices)]
