"""A PettingZoo ``ParallelEnv`` view of one swarm: agents leave as their episodes end."""

from __future__ import annotations

import functools

import numpy as np
from pettingzoo import ParallelEnv

from replicate.envs.vec_env import ACTION_SPACE, check_observation_kind, observation_space
from replicate.world.config import WorldConfig
from replicate.world.forest import Forests, Stream, generate_forests
from replicate.world.swarm import Outcome, SwarmWorld


class SwarmParallelEnv(ParallelEnv):
    """One swarm in one forest; a drone that reaches the goal, crashes or times out is removed."""

    metadata = {"name": "replicate_swarm_v0", "render_modes": []}

    def __init__(self, config: WorldConfig, forests: Forests, observation: str = "teacher"):
        """
        :param config: the world
        :param forests: forests drawn from at every reset
        :param observation: 'teacher' or 'student'
        """
        check_observation_kind(observation)
        self.config, self.forests, self.kind = config, forests, observation
        self.possible_agents = [f"drone_{i}" for i in range(config.n_drones)]
        self.agents: list[str] = []
        self.world = SwarmWorld(config, forests, 1, respawn=False)

    @functools.lru_cache(maxsize=None)
    def observation_space(self, agent):
        return observation_space(self.config, self.kind)

    @functools.lru_cache(maxsize=None)
    def action_space(self, agent):
        return ACTION_SPACE

    def reset(self, seed=None, options=None):
        if seed is not None:
            self.world.seed(seed)
        self.world.reset()
        self.agents = list(self.possible_agents)
        return self._observe(), {a: {} for a in self.agents}

    def step(self, actions):
        action = np.zeros((1, self.config.n_drones, 3))
        for agent, a in actions.items():
            action[0, self.possible_agents.index(agent)] = a
        result = self.world.step(action)
        obs = self._observe()
        rewards, terms, truncs, infos = {}, {}, {}, {}
        for agent in self.agents:
            i = self.possible_agents.index(agent)
            rewards[agent] = float(result.reward[0, i])
            terms[agent] = bool(result.terminated[0, i])
            truncs[agent] = bool(result.truncated[0, i])
            infos[agent] = {"outcome": Outcome(result.outcome[0, i]).name}
        self.agents = [a for a in self.agents if not (terms[a] or truncs[a])]
        return {a: obs[a] for a in rewards}, rewards, terms, truncs, infos

    def _observe(self) -> dict:
        obs = self.world.observation(self.kind)[0]
        return {a: obs[self.possible_agents.index(a)] for a in self.agents}


def parallel_env(speed: float = 3.0, observation: str = "teacher", length: float = 45.0,
                 n_forests: int = 100, seed: int = 0,
                 stream: Stream = Stream.EVALUATION) -> SwarmParallelEnv:
    """A swarm of five in fresh forests, as a PettingZoo parallel environment.

    :param speed: target forward speed, m/s
    :param observation: 'teacher' (42 values) or 'student' (216 values)
    :param length: map length, m (45 for the paper's evaluation, 80 for training)
    :param n_forests: forests to draw from at every reset
    :param seed: forest seed
    :param stream: which disjoint forest stream
    :return: the environment
    """
    check_observation_kind(observation)
    config = WorldConfig(speed=speed, length=length)
    return SwarmParallelEnv(config, generate_forests(config, n_forests, seed, stream), observation)
