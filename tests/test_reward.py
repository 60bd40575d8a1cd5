"""Each term of Eqs. (3)-(5) against a hand-computed value, and the batched Eq. (3)."""

import math

import numpy as np
import pytest

from replicate.world import reward as R

W = R.RewardWeights()


def test_velocity_term():
    assert R.velocity_term(W, 2.0, 1.0, 0.0, 3.0, 0.0, 0.0) == pytest.approx(-0.065 * 2.0)


@pytest.mark.parametrize("d, expected", [(0.3, -1.5 * math.exp(-0.3)), (0.49, -1.5 * math.exp(-0.49)),
                                         (0.5, 0.0), (2.0, 0.0), (math.inf, 0.0)])
def test_obstacle_term_only_within_half_a_metre_of_the_surface(d, expected):
    assert R.obstacle_term(W, d) == pytest.approx(expected)


@pytest.mark.parametrize("d, expected", [(4.0, -0.0007 * 1.0), (0.6, -math.exp(-0.6)),
                                         (2.0, 0.0), (3.0, 0.0), (0.7, 0.0)])
def test_swarm_term(d, expected):
    assert R.swarm_term(W, d) == pytest.approx(expected)


def test_acceleration_term():
    value = R.acceleration_term(W, 3.0, 4.0, 0.0, 1.0, 4.0, 2.0)
    assert value == pytest.approx(-0.0009 * 5.0 - 0.00007 * 8.0)


@pytest.mark.parametrize("z, expected", [(5.0, 0.06), (2.0, 0.03), (8.5, 0.03), (1.0, 0.03)])
def test_survival_term(z, expected):
    assert R.survival_term(W, z) == pytest.approx(expected)


@pytest.mark.parametrize("out, hit, goal, expected", [
    (True, True, True, -1000.0), (False, True, True, -450.0), (False, False, True, 10.0),
    (False, False, False, 0.123)])
def test_terminal_cases_in_the_papers_order(out, hit, goal, expected):
    assert R.terminal_case(W, out, hit, goal, 0.123) == pytest.approx(expected)


def test_step_reward_sums_the_terms_per_drone():
    e, n = 2, 5
    rng = np.random.default_rng(0)
    velocity, acc, prev = (rng.normal(size=(e, n, 3)) for _ in range(3))
    surface = rng.uniform(0.2, 3.0, (e, n, 6))
    distance = rng.uniform(0.3, 6.0, (e, n, n - 1))
    present = rng.random((e, n, n - 1)) > 0.3
    z = rng.uniform(0, 12, (e, n))
    flags = np.zeros((e, n), bool)
    out = R.step_reward(W, flags, flags, flags, velocity, np.array([3.0, 0, 0]), surface,
                        distance, present, acc, prev, z)
    i, j = 1, 3
    expected = (R.velocity_term(W, *velocity[i, j], 3.0, 0.0, 0.0)
                + sum(R.obstacle_term(W, d) for d in surface[i, j])
                + sum(R.swarm_term(W, d) for d, p in zip(distance[i, j], present[i, j]) if p)
                + R.acceleration_term(W, *acc[i, j], *prev[i, j]) + R.survival_term(W, z[i, j]))
    assert out[i, j] == pytest.approx(expected)
    crashed = flags.copy()
    crashed[i, j] = True
    out = R.step_reward(W, flags, crashed, flags, velocity, np.array([3.0, 0, 0]), surface,
                        distance, present, acc, prev, z)
    assert out[i, j] == -450.0
