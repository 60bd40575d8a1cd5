"""The swarm world: observation slots, collisions, outcomes, determinism."""

import dataclasses

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from replicate import Forests, Outcome, SwarmWorld, WorldConfig, generate_forests, Stream


def world_with(cylinders, radii, config=None, n_envs=1, respawn=False):
    """A world whose only forest is the given cylinders, without the reset jitter."""
    config = config or WorldConfig(jitter=0.0)
    forests = Forests(np.asarray(cylinders, float).reshape(1, -1, 2),
                      np.asarray(radii, float).reshape(1, -1), config.length)
    return SwarmWorld(config, forests, n_envs, seed=0, respawn=respawn)


def place(world, positions, velocities=None):
    world.position[0] = np.asarray(positions, float)
    world.velocity[0] = 0.0 if velocities is None else np.asarray(velocities, float)
    world.update_closest()


FAR = [[70.0, 9.0]] * 6  # six cylinders far from everything


def test_start_line(config, forests):
    world = SwarmWorld(config, forests, 3, seed=0)
    y = world.position[..., 1]
    assert np.all(np.abs(world.position[..., 0] - 1.0) <= 0.5)
    assert np.all(np.abs(y - np.array([-4, -2, 0, 2, 4])) <= 0.5)
    assert np.all(world.position[..., 2] == 5.0)


def test_quad_observation_slots():
    world = world_with(FAR, [0.5] * 6, WorldConfig(speed=5.0, jitter=0.0))
    world.step(np.tile([0.2, -0.4, 0.1], (1, 5, 1)))
    quad = world.quad_observation()[0, 2]
    np.testing.assert_allclose(quad[:3], [5.0, 0.0, 0.0])  # v_ref
    np.testing.assert_allclose(quad[3:6], np.array([3.0, -6.0, 1.5]) * 0.02)  # v
    assert quad[6] == pytest.approx(np.arctan2(-6.0, 3.0))  # yaw along v
    np.testing.assert_allclose(quad[7:10], [3.0, -6.0, 1.5])  # a, m/s^2
    np.testing.assert_allclose(quad[10:12], world.position[0, 2, 1:3])  # p_y, p_z (our deviation)


def test_paper_quad_observation_has_no_position():
    world = world_with(FAR, [0.5] * 6, WorldConfig(observe_position=False))
    world.step(np.tile([0.2, -0.4, 0.1], (1, 5, 1)))
    assert world.quad_observation().shape == (1, 5, 10)
    np.testing.assert_allclose(world.quad_observation()[0, 2, 7:10], [3.0, -6.0, 1.5])


def test_obstacle_observation_slots():
    cylinders = [[10.0, 0.0], [4.0, 1.0], [30.0, 0.0]]
    world = world_with(cylinders, [0.5, 0.7, 0.9])
    place(world, [[2, 0, 5], [20, 5, 5], [2, -5, 5], [2, 8, 5], [2, -8, 5]])
    obs = world.obstacle_observation()[0, 0].reshape(6, 3)
    np.testing.assert_allclose(obs[0], [2.0, 1.0, 0.7])  # nearest first, relative x, y, radius
    np.testing.assert_allclose(obs[1], [8.0, 0.0, 0.5])
    np.testing.assert_allclose(obs[2], [10.0, 10.0, 0.9])  # beyond 10 m: [10, 10], radius kept
    np.testing.assert_allclose(obs[3:], [[10.0, 10.0, 0.0]] * 3)  # missing: radius 0 too


def test_swarm_observation_slots():
    world = world_with(FAR, [0.5] * 6)
    pos = np.array([[1, 0, 5], [2, 1, 4], [3, -1, 6], [4, 2, 5], [5, 3, 3]], float)
    place(world, pos)
    swarm = world.swarm_observation()[0, 1].reshape(4, 3)
    # Nearest first: squared distances from drone 1 are 3, 9, 6 and 14 (index order 0, 2, 3, 4).
    np.testing.assert_allclose(swarm, pos[[0, 3, 2, 4]] - pos[1])


@settings(max_examples=30, deadline=None)
@given(st.lists(st.tuples(*[st.floats(-20, 20)] * 3), min_size=5, max_size=5, unique=True))
def test_swarm_observation_is_the_others_nearest_first(points):
    world = world_with(FAR, [0.5] * 6)
    pos = np.array(points, float) + [40.0, 0.0, 6.0]
    place(world, pos)
    swarm = world.swarm_observation()[0].reshape(5, 4, 3)
    for i in range(5):
        others = np.delete(pos, i, axis=0) - pos[i]
        np.testing.assert_allclose(np.sort(np.linalg.norm(swarm[i], axis=1)),
                                   np.linalg.norm(swarm[i], axis=1))  # sorted by distance
        expected = sorted(map(tuple, others))
        np.testing.assert_allclose(sorted(map(tuple, swarm[i])), expected)  # the other four


@pytest.mark.parametrize("kind, observe_position, dim", [
    ("teacher", True, 42), ("student", True, 216), ("teacher", False, 40), ("student", False, 214)])
def test_observation_sizes(config, forests, kind, observe_position, dim):
    config = dataclasses.replace(config, observe_position=observe_position)
    world = SwarmWorld(config, forests, 2, seed=0)
    obs = world.observation(kind)
    assert obs.shape == (2, 5, dim) and obs.dtype == np.float32


def test_student_observation_holds_depth_features(config, forests):
    from replicate import depth_features
    world = SwarmWorld(config, forests, 1, seed=0)
    world.step(np.tile([0.5, 0.3, 0.0], (1, 5, 1)))
    feats = depth_features(world.position[0], world.yaw[0], world.centers[0], world.radii[0])
    np.testing.assert_allclose(world.student_observation()[0, :, 24:], feats.reshape(5, -1),
                               atol=1e-6)


def test_no_tunnelling_at_full_speed():
    # A thin cylinder (r = 0.05) lies between two step end points 0.3 m apart.
    world = world_with([[10.15, 0.0]] + FAR[:5], [0.05] + [0.5] * 5,
                       WorldConfig(jitter=0.0, drone_radius=0.0))
    place(world, [[10.0, 0.0, 5.0], [1, -4, 5], [1, -8, 5], [1, 4, 5], [1, 8, 5]],
          [[15.0, 0, 0]] + [[0, 0, 0]] * 4)
    result = world.step(np.zeros((1, 5, 3)))
    assert result.outcome[0, 0] == Outcome.CYLINDER
    assert result.reward[0, 0] == -450.0
    assert result.terminated[0, 0] and not result.terminated[0, 1:].any()


def test_drones_crossing_collide():
    world = world_with(FAR, [0.5] * 6)
    place(world, [[5, -0.15, 5], [5, 0.15, 5], [1, -5, 5], [1, 5, 5], [1, 8, 5]],
          [[0, 15, 0], [0, -15, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0]])
    result = world.step(np.zeros((1, 5, 3)))
    assert list(result.outcome[0, :2]) == [Outcome.DRONE, Outcome.DRONE]
    assert not result.terminated[0, 2:].any()


@pytest.mark.parametrize("position, velocity, outcome, reward", [
    ([79.5, 0, 5], [3, 0, 0], Outcome.GOAL, 10.0),
    ([40, 9.95, 5], [0, 5, 0], Outcome.OUT_OF_MAP, -1000.0),
    ([40, 0, 0.05], [0, 0, -5], Outcome.OUT_OF_MAP, -1000.0),
])
def test_outcomes(position, velocity, outcome, reward):
    world = world_with(FAR, [0.5] * 6)
    place(world, [position, [1, -4, 5], [1, -8, 5], [1, 4, 5], [1, 8, 5]],
          [velocity] + [[0, 0, 0]] * 4)
    result = world.step(np.zeros((1, 5, 3)))
    assert result.outcome[0, 0] == outcome and result.reward[0, 0] == reward


def test_time_out_and_removed_drones_stay_put():
    config = WorldConfig(jitter=0.0, speed=7.0, length=10.0, obstacle_start=5.0,
                         time_limit_factor=0.1)
    world = world_with([[9.0, 9.0]], [0.5], config)
    for _ in range(config.max_steps - 1):
        result = world.step(np.zeros((1, 5, 3)))
        assert not result.truncated.any()
    result = world.step(np.zeros((1, 5, 3)))
    assert result.truncated.all() and (result.outcome == Outcome.TIME_OUT).all()
    frozen = world.position.copy()
    result = world.step(np.ones((1, 5, 3)))
    np.testing.assert_array_equal(world.position, frozen)
    assert (result.reward == 0).all() and not result.terminated.any()


def test_restart_respawns_the_ended_and_redraws_swarms_out_of_time(config, forests):
    world = SwarmWorld(config, forests, 2, seed=0, respawn=True)
    world.position[..., 0] += 20.0
    world.steps[:] = [config.max_steps, 5]
    centers = world.centers.copy()
    ended = np.zeros((2, 5), bool)
    ended[1, 2] = True
    world.restart(ended)
    assert list(world.steps) == [0, 5]
    assert np.all(world.position[0, :, 0] < 2) and not np.array_equal(world.centers[0], centers[0])
    np.testing.assert_array_equal(world.centers[1], centers[1])
    assert world.position[1, 2, 0] < 2 and np.all(np.delete(world.position[1, :, 0], 2) > 20)


def test_shaped_reward_of_one_step():
    world = world_with(FAR, [0.5] * 6)
    pos = np.array([[1, -4, 5], [1, -2, 5], [1, 0, 5], [1, 2, 5], [1, 4, 5]], float)
    place(world, pos)
    result = world.step(np.zeros((1, 5, 3)))
    # Hovering at 5 m in the middle of the line: velocity error 3^2, survival 0.06, and the
    # cohesion pull towards the two drones 4 m away.
    expected = -0.065 * 9 + 0.06 - 0.0007 * (1 + 1)
    assert result.reward[0, 2] == pytest.approx(expected)


def test_same_seed_same_world(config, forests):
    def run(seed):
        world = SwarmWorld(config, forests, 4, seed=seed, respawn=True)
        actions = np.random.default_rng(0).uniform(-1, 1, (50, 4, 5, 3))
        rewards = [world.step(a).reward for a in actions]
        return world.centers.copy(), world.position.copy(), np.array(rewards)

    for a, b in zip(run(3), run(3)):
        np.testing.assert_array_equal(a, b)
    assert not np.array_equal(run(3)[0], run(4)[0])


def test_forests_reproducible_and_streams_disjoint(config):
    a = generate_forests(config, 5, 0, Stream.TRAIN)
    b = generate_forests(config, 8, 0, Stream.TRAIN)
    np.testing.assert_array_equal(a.centers, b.centers[:5])
    c = generate_forests(config, 5, 0, Stream.EVALUATION)
    assert not np.isin(a.centers, c.centers).any()
    assert a.centers.shape == (5, 60, 2)  # 0.04 per m^2 over 75 m x 20 m
    assert (a.radii >= 0.4).all() and (a.radii <= 1.0).all()
    assert (a.centers[..., 0] >= 5).all() and (np.abs(a.centers[..., 1]) <= 10).all()


def test_forests_round_trip(tmp_path, forests):
    forests.save(tmp_path / "f.npz")
    loaded = Forests.load(tmp_path / "f.npz")
    np.testing.assert_array_equal(loaded.centers, forests.centers)
    assert loaded.length == forests.length


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), respawn=st.booleans())
def test_random_actions_never_nan_and_drones_stay_in_box(seed, respawn):
    config = WorldConfig()
    forests = generate_forests(config, 3, seed, Stream.TRAIN)
    world = SwarmWorld(config, forests, 2, seed=seed, respawn=respawn)
    rng = np.random.default_rng(seed)
    for _ in range(150):
        result = world.step(rng.uniform(-1.5, 1.5, (2, 5, 3)))
        obs = world.student_observation()
        assert np.isfinite(obs).all() and np.isfinite(result.reward).all()
        p = world.position
        inside = ((p[..., 0] >= 0) & (p[..., 0] <= 80) & (np.abs(p[..., 1]) <= 10)
                  & (p[..., 2] >= 0) & (p[..., 2] <= 12))
        assert np.all(inside | (result.outcome == Outcome.OUT_OF_MAP) | ~world.alive)
        if respawn:
            ended = result.terminated | result.truncated
            world.spawn(ended)


def test_cylinder_queries_match_brute_force(rng):
    from replicate.world.proximity import query_cylinders, sort_by_x
    centers = np.column_stack([rng.uniform(5, 80, (8, 60)).ravel(),
                               rng.uniform(-10, 10, (8, 60)).ravel()]).reshape(8, 60, 2)
    radii = rng.uniform(0.4, 1.0, (8, 60))
    centers, radii = sort_by_x(centers, radii)
    start = np.column_stack([rng.uniform(0, 80, 40), rng.uniform(-10, 10, 40),
                             np.full(40, 5.0)]).reshape(8, 5, 3)
    end = start + rng.uniform(-0.3, 0.3, start.shape)
    hit, relative, radius, surface = query_cylinders(start, end, centers, radii, 0.25, 6, 10.0)
    for e in range(8):
        for i in range(5):
            rel = centers[e] - end[e, i, :2]
            dist = np.linalg.norm(rel, axis=1)
            order = np.argsort(dist)[:6]
            np.testing.assert_allclose(radius[e, i], radii[e, order])
            np.testing.assert_allclose(surface[e, i], dist[order] - radii[e, order])
            expected = np.where(dist[order, None] > 10, 10.0, rel[order])
            np.testing.assert_allclose(relative[e, i], expected)
            # Swept test, densely sampled along the segment.
            s = np.linspace(0, 1, 2001)[:, None]
            path = start[e, i, :2] + s * (end[e, i, :2] - start[e, i, :2])
            gaps = np.linalg.norm(path[:, None] - centers[e][None], axis=2) - radii[e] - 0.25
            assert hit[e, i] == (gaps.min() < 0)


def test_density_fraction_thins_the_forest(config, forests):
    world = SwarmWorld(config, forests, 3, seed=0)
    world.density_fraction = 0.25
    world.reset()
    on_map = world.centers[..., 0] > -1.0
    assert (on_map.sum(axis=1) == 15).all()  # ceil(0.25 * 60)
    assert (world.radii[~on_map] == 0).all()
    world.density_fraction = 1.0
    world.reset()
    assert (world.centers[..., 0] > 0).sum() > 3 * 55


def test_one_decision_holds_the_action_for_control_steps():
    config = WorldConfig()
    forests = generate_forests(config, 2, 0, Stream.TRAIN)
    per_dt = SwarmWorld(config, forests, 3, seed=1)
    held = SwarmWorld(dataclasses.replace(config, control_steps=5), forests, 3, seed=1)
    action = np.random.default_rng(0).uniform(-1, 1, (3, 5, 3))
    reward = sum(per_dt.step(action).reward for _ in range(5))
    np.testing.assert_allclose(held.step(action).reward, reward)
    np.testing.assert_array_equal(held.position, per_dt.position)


def test_a_drone_ending_inside_a_decision_keeps_its_outcome_and_stops():
    def scene(control_steps):
        config = WorldConfig(jitter=0.0, control_steps=control_steps)
        world = world_with([[11.5, 0.0]] + FAR[:5], [1.0] + [0.5] * 5, config)
        place(world, [[9.5, 0.0, 5.0], [1, -4, 5], [1, -8, 5], [1, 4, 5], [1, 8, 5]],
              [[15.0, 0, 0]] + [[0, 0, 0]] * 4)
        return world

    per_dt, held = scene(1), scene(5)
    # At 15 m/s the drone meets the cylinder's surface (x = 10.5 - 0.25) in its 3rd step.
    rewards = [per_dt.step(np.zeros((1, 5, 3))).reward[0, 0] for _ in range(3)]
    assert not per_dt.alive[0, 0]
    result = held.step(np.zeros((1, 5, 3)))
    assert result.outcome[0, 0] == Outcome.CYLINDER and result.terminated[0, 0]
    assert result.reward[0, 0] == pytest.approx(sum(rewards))  # nothing after the crash
    np.testing.assert_array_equal(held.position[0, 0], per_dt.position[0, 0])
    assert (result.outcome[0, 1:] == Outcome.FLYING).all()
