"""DAgger's rollouts (Alg. 1 lines 6-8)."""

import numpy as np

from replicate import SwarmWorld, WorldConfig, generate_forests, Stream
from replicate.training.dagger import collect


class Forward:
    """A stand-in policy that flies straight ahead and records each swarm's clock when asked."""

    def __init__(self, world: SwarmWorld):
        self.world, self.clocks = world, []

    def act(self, obs: np.ndarray) -> np.ndarray:
        self.clocks.append(self.world.steps.copy())
        action = np.zeros(obs.shape[:-1] + (3,), np.float32)
        action[..., 0] = 0.3
        return action


def test_rollouts_longer_than_the_time_limit_restart_the_swarm():
    config = WorldConfig(speed=7.0, length=20.0, obstacle_start=15.0, control_steps=5)
    world = SwarmWorld(config, generate_forests(config, 2, 0, Stream.TRAIN), 2, seed=0, respawn=True)
    teacher = Forward(world)
    limit = -(-config.max_steps // config.control_steps)  # decisions
    obs, labels = collect(world, teacher, Forward(world), 0.5, horizon=3 * limit)
    assert len(obs) == len(labels) == 3 * limit * 2 * config.n_drones
    # Every sample comes from a swarm inside its time limit, not from drones timing out at the line.
    assert max(clock.max() for clock in teacher.clocks) < config.max_steps
