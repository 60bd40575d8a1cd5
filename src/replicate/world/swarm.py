"""E swarms of N drones, each in its own forest, stepped together as arrays.

The state is plain arrays with (env, drone) as the leading dimensions; resets are masks. Two
modes decide what happens to a drone whose episode ends while its swarm flies on:

- ``respawn=True`` (training): it starts again at its slot on the start line of the same
  forest, so every drone yields a transition every step as a VecEnv requires. The forest is
  redrawn when the swarm's clock reaches the time limit.
- ``respawn=False`` (evaluation, PettingZoo): it leaves the world: it no longer moves, collides
  or earns reward, and the others keep seeing it where it stopped.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

import numpy as np

from replicate.world.camera import depth_features_batched
from replicate.world.config import WorldConfig
from replicate.world.dynamics import integrate, scale_action
from replicate.world.forest import Forests
from replicate.world.proximity import query_cylinders, query_drones, sort_by_x
from replicate.world import reward as R

def teacher_obs_dim(config: WorldConfig) -> int:
    """o_quad (12, or the paper's 10) + o_obs (3 per cylinder: 18) + o_swarm (3 (N-1): 12)."""
    return config.quad_obs_dim + 3 * config.n_obstacles_observed + 3 * (config.n_drones - 1)


def student_obs_dim(config: WorldConfig) -> int:
    """o_quad (12, or the paper's 10) + o_swarm (12) + o_depth (pooled pixels: 192)."""
    rows, cols = config.camera.pooled_shape
    return config.quad_obs_dim + 3 * (config.n_drones - 1) + rows * cols


class Outcome(IntEnum):
    """How a drone's step ended."""

    FLYING = 0
    GOAL = 1
    CYLINDER = 2
    DRONE = 3
    OUT_OF_MAP = 4
    TIME_OUT = 5


@dataclass
class StepResult:
    """What one step of the world returns, per (env, drone)."""

    reward: np.ndarray
    """(E, N) Eq. (3)"""
    outcome: np.ndarray
    """(E, N) :class:`Outcome` codes; FLYING for drones that go on (or were already gone)"""
    terminated: np.ndarray
    """(E, N) the drone's episode ended at the goal or in a failure"""
    truncated: np.ndarray
    """(E, N) the drone's episode ran into the time limit"""


class SwarmWorld:
    """E forests × N drones with the point-mass dynamics, collisions and reward of Sec. II."""

    def __init__(self, config: WorldConfig, forests: Forests, n_envs: int, seed: int | None = None,
                 respawn: bool = True, weights: R.RewardWeights = R.RewardWeights()):
        """
        :param config: the world's parameters
        :param forests: configurations to draw from at every reset
        :param n_envs: number of swarms E
        :param seed: seed of the reset randomness (forest choice, jitters)
        :param respawn: respawn ended drones (training) or remove them (evaluation)
        :param weights: reward coefficients
        """
        if n_envs < 1:
            raise ValueError(f"n_envs must be in [1, inf), got {n_envs}")
        if abs(forests.length - config.length) > 1e-9:
            raise ValueError(f"forests were drawn for length {forests.length:g} m, "
                             f"the world has length {config.length:g} m")
        self.config, self.forests, self.weights, self.respawn = config, forests, weights, respawn
        self.density_fraction = 1.0
        """share of each configuration's cylinders placed at a reset: a training curriculum's
        knob; 1 is the pinned forest, and evaluation never changes it"""
        self.n_envs, self.n_drones = n_envs, config.n_drones
        self.rng = np.random.default_rng(seed)
        e, n, m = n_envs, config.n_drones, forests.radii.shape[1]
        k = config.n_obstacles_observed
        self._closest = (np.zeros((e, n, k, 2)), np.zeros((e, n, k)))  # o_obs cache
        self.position = np.zeros((e, n, 3))
        self.velocity = np.zeros((e, n, 3))
        self.acceleration = np.zeros((e, n, 3))
        self.yaw = np.zeros((e, n))
        self.alive = np.ones((e, n), dtype=bool)
        self.steps = np.zeros(e, dtype=np.int64)
        self.forest_index = np.zeros(e, dtype=np.int64)
        self.centers = np.zeros((e, m, 2))
        self.radii = np.zeros((e, m))
        self.reference = np.array([config.speed, 0.0, 0.0])
        # Start line across y, centred on y = 0 (Sec. II-B domain randomisation adds jitter).
        self.slots = (np.arange(n) - (n - 1) / 2) * config.spacing
        self.others = np.array([[k for k in range(n) if k != i] for i in range(n)], dtype=np.int64)
        self.reset()

    def seed(self, seed: int | None) -> None:
        """Restart the reset randomness from ``seed``."""
        self.rng = np.random.default_rng(seed)

    def reset(self, envs: np.ndarray | None = None, forest_index: np.ndarray | None = None) -> None:
        """Draw a new forest and a new start for every swarm in ``envs`` (a bool mask, or all).

        :param envs: (E,) bool mask of swarms to reset
        :param forest_index: which configuration each reset swarm gets; random if None
        """
        envs = np.ones(self.n_envs, dtype=bool) if envs is None else envs
        idx = np.flatnonzero(envs)
        if len(idx) == 0:
            return
        jitter = self.config.jitter
        if forest_index is None:
            forest_index = self.rng.integers(len(self.forests), size=len(idx))
        self.forest_index[idx] = forest_index
        centers = (self.forests.centers[self.forest_index[idx]]
                   + self.rng.uniform(-jitter, jitter, self.centers[idx].shape))
        radii = self.forests.radii[self.forest_index[idx]].copy()
        if self.density_fraction < 1.0:
            # Cylinders are i.i.d., so the first k of a configuration are a sparser forest;
            # the others go far off the map with radius 0, where nothing ever meets them.
            k = int(np.ceil(self.density_fraction * radii.shape[1]))
            centers[:, k:] = (-1e6, 0.0)
            radii[:, k:] = 0.0
        self.centers[idx], self.radii[idx] = sort_by_x(centers, radii)
        self.steps[idx] = 0
        drones = np.zeros((self.n_envs, self.n_drones), dtype=bool)
        drones[idx] = True
        self.spawn(drones)

    def spawn(self, drones: np.ndarray) -> None:
        """Put the drones in the (E, N) bool mask back at their start slots, at rest.

        :param drones: (E, N) mask
        """
        count = int(drones.sum())
        if count == 0:
            return
        c = self.config
        env_idx, drone_idx = np.nonzero(drones)
        offset = self.rng.uniform(-c.start_jitter, c.start_jitter, (count, 2))
        start = np.empty((count, 3))
        start[:, 0] = c.start_x + offset[:, 0]
        start[:, 1] = self.slots[drone_idx] + offset[:, 1]
        start[:, 2] = c.start_z
        self.position[env_idx, drone_idx] = start
        self.velocity[env_idx, drone_idx] = 0.0
        self.acceleration[env_idx, drone_idx] = 0.0
        self.yaw[env_idx, drone_idx] = 0.0
        self.alive[env_idx, drone_idx] = True
        self.update_closest(np.unique(env_idx))

    def restart(self, ended: np.ndarray, together: np.ndarray | None = None) -> np.ndarray:
        """Training's rule for ended episodes: the drones in ``ended`` go back to their start slots,
        and a swarm whose clock reached the time limit gets a new forest and a new start.

        A swarm in ``together`` instead gets a new forest and a new start as soon as any of its
        drones ends, so in training, as in evaluation, drones fly beside swarm-mates that started
        with them; its drones still flying are cut short.

        :param ended: (E, N) mask of the drones whose episode ended in the last step
        :param together: (E,) mask of the swarms that restart as a whole (None: none)
        :return: (E, N) mask of the drones cut short (flying in a swarm that restarted)
        """
        whole = ended.any(axis=1) & (False if together is None else together)
        self.reset(whole)
        self.spawn(ended & ~whole[:, None])
        self.reset(self.steps >= self.config.max_steps)
        return whole[:, None] & ~ended

    def update_closest(self, envs=slice(None)) -> None:
        """Recompute the closest cylinders (o_obs) of the swarms ``envs`` after drones moved."""
        c = self.config
        position = self.position[envs]
        _, relative, radius, _ = query_cylinders(
            position, position, self.centers[envs], self.radii[envs], c.drone_radius,
            c.n_obstacles_observed, c.sensing_range)
        self._closest[0][envs] = relative
        self._closest[1][envs] = radius

    def step(self, action: np.ndarray) -> StepResult:
        """Hold one policy decision for ``config.control_steps`` time steps.

        Rewards add up over the held steps; a drone whose episode ends inside them keeps that
        outcome and moves no more until the caller respawns it.

        :param action: (E, N, 3) policy outputs in [-1, 1] (clipped), ignored for removed drones
        :return: rewards, outcomes and episode ends per drone
        """
        total = self.physics_step(action)
        for _ in range(self.config.control_steps - 1):
            if not self.alive.any():
                break
            result = self.physics_step(action)
            total.reward += result.reward
            # A drone ends at most once, so a non-FLYING outcome is always its first.
            total.outcome = np.where(result.outcome != Outcome.FLYING, result.outcome,
                                     total.outcome)
            total.terminated |= result.terminated
            total.truncated |= result.truncated
        return total

    def physics_step(self, action: np.ndarray) -> StepResult:
        """Advance every swarm by one time step dt (Eq. 1).

        :param action: (E, N, 3) policy outputs in [-1, 1] (clipped), ignored for removed drones
        :return: rewards, outcomes and episode ends per drone
        """
        c, w = self.config, self.weights
        flying = self.alive.copy()
        acc = scale_action(action, c.max_acceleration) * flying[..., None]
        start = self.position
        position, velocity, yaw = integrate(start, self.velocity, self.yaw, acc, c.dt)
        keep = ~flying[..., None]
        position = np.where(keep, start, position)
        velocity = np.where(keep, self.velocity, velocity)
        yaw = np.where(flying, yaw, self.yaw)

        hit_cylinder, relative, radius, surface = query_cylinders(
            start, position, self.centers, self.radii, c.drone_radius, c.n_obstacles_observed,
            c.sensing_range)
        distance, hit_drone = query_drones(start, position, flying, c.drone_radius)
        half_width = c.width / 2
        out = ((position[..., 0] < 0) | (position[..., 0] > c.length)
               | (np.abs(position[..., 1]) > half_width)
               | (position[..., 2] < 0) | (position[..., 2] > c.height))
        collided = hit_cylinder | hit_drone
        reached = position[..., 0] >= c.length - c.goal_margin

        present = flying[:, self.others]  # (E, N, N-1): which other drones still fly
        reward = R.step_reward(w, out, collided, reached, velocity, self.reference, surface,
                               distance, present, acc, self.acceleration, position[..., 2])
        terminated = flying & (out | collided | reached)
        self.steps += 1
        timed_out = (self.steps >= c.max_steps)[:, None] & flying & ~terminated
        # Same order of precedence as Eq. (3).
        o = Outcome
        outcome = np.where(out, o.OUT_OF_MAP.value, np.where(
            hit_cylinder, o.CYLINDER.value, np.where(hit_drone, o.DRONE.value, np.where(
                reached, o.GOAL.value, np.where(timed_out, o.TIME_OUT.value, o.FLYING.value)))))
        outcome = flying * outcome
        reward = flying * reward

        self.position, self.velocity, self.yaw = position, velocity, yaw
        self.acceleration = acc
        self.alive = flying & ~terminated & ~timed_out
        self._closest = (relative, radius)  # o_obs at the new positions, until a respawn
        return StepResult(reward, outcome, terminated, timed_out)

    # ----- observations (Sec. II-B, II-C); ``envs`` selects swarms (an index array or slice) -----

    def quad_observation(self, envs=slice(None)) -> np.ndarray:
        """o_quad = [v_ref, v, psi, a] and, if the config observes it, [p_y, p_z]: (E, N, 12)."""
        velocity = self.velocity[envs]
        out = np.empty(velocity.shape[:2] + (self.config.quad_obs_dim,))
        out[..., 0:3] = self.reference
        out[..., 3:6] = velocity
        out[..., 6] = self.yaw[envs]
        out[..., 7:10] = self.acceleration[envs]
        if self.config.observe_position:
            out[..., 10:12] = self.position[envs][..., 1:3]
        return out

    def swarm_observation(self, envs=slice(None)) -> np.ndarray:
        """o_swarm: the other drones' positions relative to this one, world frame, nearest first
        (as o_obs): (E, N, 12)."""
        position = self.position[envs]
        rel = position[:, self.others] - position[:, :, None]
        # Nearest first gives each input slot a fixed meaning (the closest neighbour), which
        # index order does not; measured in reports/exploration/probes_3 (58.0 -> 69.8 %).
        order = np.argsort(np.einsum("endk,endk->end", rel, rel), axis=-1, kind="stable")
        rel = np.take_along_axis(rel, order[..., None], axis=2)
        return rel.reshape(len(position), self.n_drones, -1)

    def obstacle_observation(self, envs=slice(None)) -> np.ndarray:
        """o_obs: (x, y, r) of the six closest cylinders relative to the drone: (E, N, 18)."""
        relative, radius = self._closest
        relative, radius = relative[envs], radius[envs]
        out = np.empty(radius.shape + (3,))
        out[..., :2] = relative
        out[..., 2] = radius
        return out.reshape(len(out), self.n_drones, -1)

    def depth_observation(self, envs=slice(None)) -> np.ndarray:
        """o_depth: the min-pooled depth image, flattened: (E, N, 192)."""
        c = self.config
        # A drone that just left the map is rendered from the nearest point inside it.
        position = np.clip(self.position[envs], [-np.inf, -np.inf, 0.0],
                           [np.inf, np.inf, c.cylinder_height])
        feats = depth_features_batched(position, self.yaw[envs], self.centers[envs],
                                       self.radii[envs], c.camera, c.cylinder_height)
        return feats.reshape(len(position), self.n_drones, -1)

    def teacher_observation(self, envs=slice(None)) -> np.ndarray:
        """[o_quad, o_obs, o_swarm]: (E, N, 42) float32 (40 with the paper's o_quad)."""
        return self._stack([self.quad_observation(envs), self.obstacle_observation(envs),
                            self.swarm_observation(envs)])

    def student_observation(self, envs=slice(None)) -> np.ndarray:
        """[o_quad, o_swarm, o_depth]: (E, N, 216) float32 (214 with the paper's o_quad)."""
        return self._stack([self.quad_observation(envs), self.swarm_observation(envs),
                            self.depth_observation(envs)])

    @staticmethod
    def _stack(parts: list[np.ndarray]) -> np.ndarray:
        sizes = np.cumsum([0] + [p.shape[-1] for p in parts])
        out = np.empty(parts[0].shape[:-1] + (sizes[-1],), dtype=np.float32)
        for part, lo, hi in zip(parts, sizes[:-1], sizes[1:]):
            out[..., lo:hi] = part
        return out

    def observation(self, kind: str, envs=slice(None)) -> np.ndarray:
        """Teacher or student observation by name, for the swarms ``envs``."""
        return self.teacher_observation(envs) if kind == "teacher" else self.student_observation(envs)
