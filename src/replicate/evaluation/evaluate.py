"""Fly a policy's swarms through forests they have never seen (Sec. III) and score them."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from tqdm import tqdm

from replicate.policies import Policy
from replicate.world.config import WorldConfig
from replicate.world.forest import Forests
from replicate.world.swarm import Outcome, SwarmWorld

FAILURES = {"cylinder": Outcome.CYLINDER, "drone": Outcome.DRONE,
            "out_of_map": Outcome.OUT_OF_MAP, "time_out": Outcome.TIME_OUT}


def wilson_interval(successes: int, n: int, z: float = 1.96) -> tuple[float, float]:
    """Wilson score interval of a binomial proportion (95 % for z = 1.96).

    :param successes: number of successes
    :param n: number of trials
    :return: (low, high)
    """
    if n == 0:
        return (0.0, 1.0)
    p = successes / n
    denom = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom
    return (max(0.0, centre - half), min(1.0, centre + half))


@dataclass
class Evaluation:
    """What a batch of evaluation episodes produced."""

    outcome: np.ndarray
    """(episodes, N) final :class:`Outcome` of every drone"""
    vx: np.ndarray
    """v_x of every drone at every step it flew, flattened"""
    trajectories: dict
    """positions, v_x and flying masks of the first episodes, with their forests"""

    def metrics(self) -> dict:
        """Table II's numbers and the failure breakdown."""
        n = self.outcome.size
        successes = int(np.sum(self.outcome == Outcome.GOAL))
        low, high = wilson_interval(successes, n)
        return {
            "success_rate": successes / n, "success_ci95": [low, high],
            "mean_vx": float(self.vx.mean()), "std_vx": float(self.vx.std()),
            "max_vx": float(self.vx.max()), "n_drones": n, "n_episodes": len(self.outcome),
            "successes": successes,
            "failures": {k: int(np.sum(self.outcome == o)) for k, o in FAILURES.items()},
        }


def evaluate_policy(policy: Policy, config: WorldConfig, forests: Forests, episodes: int,
                    seed: int, keep: int = 0, progress: bool = True) -> Evaluation:
    """Fly ``episodes`` swarms at once, swarm ``k`` in forest ``k mod len(forests)``.

    A drone's episode ends at the goal, on a collision, out of the map or at the time limit;
    ended drones leave the world while the others fly on.

    :param policy: teacher or student
    :param config: the world (speed, map length)
    :param forests: evaluation forests
    :param episodes: number of experiments
    :param seed: seed of the cylinder and start jitter
    :param keep: how many episodes' trajectories to keep
    :param progress: show a progress bar
    :return: outcomes, v_x samples, trajectories
    """
    policy.check_world(config)
    world = SwarmWorld(config, forests, episodes, seed=seed, respawn=False)
    world.reset(forest_index=np.arange(episodes) % len(forests))
    outcome = np.zeros((episodes, config.n_drones), dtype=np.int64)
    vx, positions, speeds, flying = [], [world.position[:keep].copy()], [], []
    decisions = math.ceil(config.max_steps / config.control_steps)  # each holds control_steps x dt
    with tqdm(total=decisions, desc=f"evaluate {policy.kind}", disable=not progress,
              mininterval=2) as bar:
        while world.alive.any():
            was_flying = world.alive.copy()
            result = world.step(policy.act(world.observation(policy.kind)))
            ended = result.terminated | result.truncated
            outcome[ended] = result.outcome[ended]
            vx.append(world.velocity[..., 0][was_flying])
            positions.append(world.position[:keep].copy())
            speeds.append(world.velocity[:keep, :, 0].copy())
            flying.append(was_flying[:keep])
            bar.update()
    trajectories = {
        "position": np.stack(positions[1:]) if keep else np.zeros((0, 0, config.n_drones, 3)),
        "start": positions[0], "vx": np.stack(speeds) if keep else np.zeros(0),
        "flying": np.stack(flying) if keep else np.zeros(0, bool),
        "outcome": outcome[:keep], "centers": world.centers[:keep].copy(),
        "radii": world.radii[:keep].copy(), "forest_index": world.forest_index[:keep].copy(),
    }
    return Evaluation(outcome, np.concatenate(vx), trajectories)
