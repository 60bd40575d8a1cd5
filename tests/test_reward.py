"""Each term of Eqs. (3)-(5) against a hand-computed value."""

import math

import numpy as np
import pytest

from replicate.world import reward as R

W = R.RewardWeights()


def test_velocity_term():
    value = R.velocity_reward(W, np.array([2.0, 1.0, 0.0]), np.array([3.0, 0.0, 0.0]))
    assert value == pytest.approx(-0.065 * 2.0)


def test_obstacle_term_only_within_half_a_metre_of_the_surface():
    d = np.array([0.3, 0.49, 0.5, 2.0, np.inf, 7.0])
    assert R.obstacle_reward(W, d) == pytest.approx(-1.5 * (math.exp(-0.3) + math.exp(-0.49)))


def test_swarm_term():
    d = np.array([4.0, 0.6, 2.0, 5.0])
    present = np.array([True, True, True, False])
    expected = -0.0007 * (4.0 - 3.0) + -1.0 * math.exp(-0.6)
    assert R.swarm_reward(W, d, present) == pytest.approx(expected)


def test_acceleration_term():
    a, prev = np.array([3.0, 4.0, 0.0]), np.array([1.0, 4.0, 2.0])
    assert R.acceleration_reward(W, a, prev) == pytest.approx(-0.0009 * 5.0 - 0.00007 * 8.0)


@pytest.mark.parametrize("z, expected", [(5.0, 0.06), (2.0, 0.03), (8.5, 0.03), (1.0, 0.03)])
def test_survival_term(z, expected):
    assert R.survival_reward(W, np.array(z)) == pytest.approx(expected)


@pytest.mark.parametrize("out, hit, goal, expected", [
    (True, True, True, -1000.0), (False, True, True, -450.0), (False, False, True, 10.0),
    (False, False, False, 0.123)])
def test_terminal_cases_in_the_papers_order(out, hit, goal, expected):
    value = R.total_reward(W, out_of_map=np.array(out), collided=np.array(hit),
                           reached=np.array(goal), shaped=np.array(0.123))
    assert value == pytest.approx(expected)
