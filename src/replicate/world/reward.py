"""The teacher's reward, Eqs. (3)-(5), with the paper's lambda values.

Each term is a scalar function of one drone (numba-compiled, callable from Python too);
:func:`step_reward` applies Eqs. (3)-(4) to every drone of every swarm in one compiled pass.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numba
import numpy as np


class RewardWeights(NamedTuple):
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
    band_low: float = 2.0
    """lower edge of the rewarded altitude band, m"""
    band_high: float = 8.0
    """upper edge of the rewarded altitude band, m"""


@numba.njit(cache=True)
def velocity_term(w, vx, vy, vz, ref_x, ref_y, ref_z):
    """r_vel = lambda_1 ||v - v_ref||^2."""
    return w.velocity * ((vx - ref_x) ** 2 + (vy - ref_y) ** 2 + (vz - ref_z) ** 2)


@numba.njit(cache=True)
def obstacle_term(w, surface_distance):
    """One cylinder's share of r_obs: lambda_2 exp(-d) if d < 0.5 m (d to its surface)."""
    if surface_distance < w.obstacle_distance:
        return w.obstacle * math.exp(-surface_distance)
    return 0.0


@numba.njit(cache=True)
def swarm_term(w, distance):
    """One other drone's share of r_swarm: lambda_3 (d - 3) beyond 3 m, lambda_4 exp(-d) within 0.7 m."""
    if distance > w.cohesion_distance:
        return w.cohesion * (distance - w.cohesion_distance)
    if distance < w.separation_distance:
        return w.separation * math.exp(-distance)
    return 0.0


@numba.njit(cache=True)
def acceleration_term(w, ax, ay, az, prev_x, prev_y, prev_z):
    """r_acc = lambda_5 ||a_t|| + lambda_6 ||a_t - a_{t-1}||^2, accelerations in m/s^2."""
    jerk2 = (ax - prev_x) ** 2 + (ay - prev_y) ** 2 + (az - prev_z) ** 2
    return w.acceleration * math.sqrt(ax * ax + ay * ay + az * az) + w.jerk * jerk2


@numba.njit(cache=True)
def survival_term(w, z):
    """r_surv: 0.06 inside the 2-8 m band, 0.03 outside (0 on collision, set by Eq. 3)."""
    return w.survive_inside_band if w.band_low < z < w.band_high else w.survive_outside_band


@numba.njit(cache=True)
def terminal_case(w, out_of_map, collided, reached, shaped):
    """Eq. (3): the first case that applies, in the paper's order."""
    if out_of_map:
        return w.out_of_map
    if collided:
        return w.collision
    if reached:
        return w.goal
    return shaped


def step_reward(w: RewardWeights, out_of_map: np.ndarray, collided: np.ndarray,
                reached: np.ndarray, velocity: np.ndarray, reference: np.ndarray,
                surface: np.ndarray, distance: np.ndarray, present: np.ndarray,
                acceleration: np.ndarray, previous: np.ndarray,
                altitude: np.ndarray) -> np.ndarray:
    """Eq. (3) for every drone, with r_tot of Eq. (4) where no terminal case applies.

    :param out_of_map: (E, N) the drone left the map
    :param collided: (E, N) it hit a cylinder or a drone
    :param reached: (E, N) it reached the goal line
    :param velocity: (E, N, 3) v after the step
    :param reference: (3,) v_ref
    :param surface: (E, N, 6) distances to the closest cylinders' surfaces
    :param distance: (E, N, N-1) distances to the other drones
    :param present: (E, N, N-1) which other drones are still flying
    :param acceleration: (E, N, 3) applied a_t, m/s^2
    :param previous: (E, N, 3) a_{t-1}
    :param altitude: (E, N) z after the step
    :return: (E, N)
    """
    out = np.empty(altitude.shape)
    _reward_kernel(w, out_of_map, collided, reached, velocity, reference, surface, distance,
                   present, acceleration, previous, altitude, out)
    return out


@numba.njit(cache=True)
def _reward_kernel(w, out_of_map, collided, reached, velocity, reference, surface, distance,
                   present, acceleration, previous, altitude, out):
    for e in range(out.shape[0]):
        for i in range(out.shape[1]):
            v, a, p = velocity[e, i], acceleration[e, i], previous[e, i]
            total = velocity_term(w, v[0], v[1], v[2], reference[0], reference[1], reference[2])
            for m in range(surface.shape[2]):
                total += obstacle_term(w, surface[e, i, m])
            for k in range(distance.shape[2]):
                if present[e, i, k]:
                    total += swarm_term(w, distance[e, i, k])
            total += acceleration_term(w, a[0], a[1], a[2], p[0], p[1], p[2])
            total += survival_term(w, altitude[e, i])
            out[e, i] = terminal_case(w, out_of_map[e, i], collided[e, i], reached[e, i], total)
