"""The teacher's reward, Eqs. (3)-(5), with the paper's lambda values."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class RewardWeights:
    """Coefficients of Eq. (5) and the terminal rewards of Eq. (3)."""

    velocity: float = -0.065
    """lambda_1: squared velocity-tracking error"""
    obstacle: float = -1.5
    """lambda_2: closeness to each of the six closest cylinders"""
    cohesion: float = -0.0007
    """lambda_3: distance beyond 3 m to each other drone"""
    separation: float = -1.0
    """lambda_4: closeness within 0.7 m to each other drone"""
    acceleration: float = -0.0009
    """lambda_5: acceleration magnitude"""
    jerk: float = -0.00007
    """lambda_6: squared change of acceleration"""
    out_of_map: float = -1000.0
    """reward for leaving the map"""
    collision: float = -450.0
    """reward for hitting a cylinder or a drone"""
    goal: float = 10.0
    """reward for reaching the goal line"""
    obstacle_distance: float = 0.5
    """r_obs is active below this distance to a cylinder's surface, m"""
    cohesion_distance: float = 3.0
    """r_swarm pulls drones farther apart than this, m"""
    separation_distance: float = 0.7
    """r_swarm pushes drones closer than this, m"""
    survive_inside_band: float = 0.06
    """r_surv while 2 m < z < 8 m"""
    survive_outside_band: float = 0.03
    """r_surv otherwise"""
    band: tuple[float, float] = (2.0, 8.0)
    """the rewarded altitude band, m"""


def velocity_reward(w: RewardWeights, velocity: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """r_vel = lambda_1 ||v - v_ref||^2."""
    return w.velocity * np.sum((velocity - reference) ** 2, axis=-1)


def obstacle_reward(w: RewardWeights, surface_distance: np.ndarray) -> np.ndarray:
    """r_obs = sum_i lambda_2 exp(-d_i) over the closest cylinders with d_i < 0.5 m.

    :param surface_distance: (..., 6) drone centre to cylinder surface, m
    """
    near = surface_distance < w.obstacle_distance
    return w.obstacle * np.sum(near * np.exp(-surface_distance), axis=-1)


def swarm_reward(w: RewardWeights, distance: np.ndarray, present: np.ndarray) -> np.ndarray:
    """r_swarm: lambda_3 (d - 3) beyond 3 m, lambda_4 exp(-d) within 0.7 m, per other drone.

    :param distance: (..., K) centre distances to the other drones, m
    :param present: (..., K) which of them are still flying
    """
    far = (distance > w.cohesion_distance) * (w.cohesion * (distance - w.cohesion_distance))
    close = (distance < w.separation_distance) * (w.separation * np.exp(-distance))
    return np.sum(present * (far + close), axis=-1)


def acceleration_reward(w: RewardWeights, acceleration: np.ndarray,
                        previous: np.ndarray) -> np.ndarray:
    """r_acc = lambda_5 ||a_t|| + lambda_6 ||a_t - a_{t-1}||^2, accelerations in m/s^2."""
    jerk = acceleration - previous
    return (w.acceleration * np.sqrt(np.sum(acceleration * acceleration, axis=-1))
            + w.jerk * np.sum(jerk * jerk, axis=-1))


def survival_reward(w: RewardWeights, altitude: np.ndarray) -> np.ndarray:
    """r_surv: 0.06 inside the 2-8 m band, 0.03 outside (0 on collision, set by Eq. 3)."""
    low, high = w.band
    inside = (altitude > low) & (altitude < high)
    return np.where(inside, w.survive_inside_band, w.survive_outside_band)


def total_reward(w: RewardWeights, *, out_of_map: np.ndarray, collided: np.ndarray,
                 reached: np.ndarray, shaped: np.ndarray) -> np.ndarray:
    """Eq. (3): the first case that applies, in the paper's order.

    :param shaped: r_tot of Eq. (4)
    """
    return np.where(out_of_map, w.out_of_map,
                    np.where(collided, w.collision, np.where(reached, w.goal, shaped)))
