"""Point-mass quadrotor dynamics, Eq. (1)."""

from __future__ import annotations

import numpy as np

MIN_SPEED_FOR_YAW = 1e-3
"""below this horizontal speed (m/s) the yaw keeps its last value"""


def scale_action(action: np.ndarray, max_acceleration: float) -> np.ndarray:
    """Map a policy output in [-1, 1]^3 to a world-frame acceleration, clipped per axis.

    :param action: (..., 3) policy output
    :param max_acceleration: per-axis limit, m/s^2 (15 in the paper)
    :return: (..., 3) acceleration, m/s^2
    """
    if not np.isfinite(np.sum(action)):  # one sum is cheaper than a mask over every entry
        raise ValueError("action must be finite, in [-1, 1] (clipped outside); got NaN or inf")
    return np.minimum(np.maximum(action, -1.0), 1.0) * max_acceleration


def integrate(position: np.ndarray, velocity: np.ndarray, yaw: np.ndarray,
              acceleration: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One explicit Euler step of Eq. (1); the position advances with the *old* velocity.

    :param position: (..., 3) p_t, m
    :param velocity: (..., 3) v_t, m/s
    :param yaw: (...) psi_t, rad
    :param acceleration: (..., 3) a_t, m/s^2
    :param dt: time step, s
    :return: p_{t+1}, v_{t+1}, psi_{t+1}
    """
    new_position = position + velocity * dt
    new_velocity = velocity + acceleration * dt
    moving = np.hypot(new_velocity[..., 0], new_velocity[..., 1]) > MIN_SPEED_FOR_YAW
    new_yaw = np.where(moving, np.arctan2(new_velocity[..., 1], new_velocity[..., 0]), yaw)
    return new_position, new_velocity, new_yaw
