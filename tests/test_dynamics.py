import numpy as np
import pytest

from replicate.world.dynamics import integrate, scale_action


def test_euler_step_uses_old_velocity():
    p, v = np.array([1.0, 2.0, 3.0]), np.array([4.0, -1.0, 0.5])
    a = np.array([10.0, 0.0, -5.0])
    p1, v1, yaw = integrate(p, v, np.array(0.0), a, 0.02)
    np.testing.assert_allclose(p1, p + v * 0.02)
    np.testing.assert_allclose(v1, v + a * 0.02)
    assert yaw == pytest.approx(np.arctan2(v1[1], v1[0]))


def test_yaw_held_when_still():
    _, _, yaw = integrate(np.zeros(3), np.zeros(3), np.array(0.7), np.zeros(3), 0.02)
    assert yaw == pytest.approx(0.7)


@pytest.mark.parametrize("action, expected", [([2.0, -3.0, 0.5], [15.0, -15.0, 7.5]),
                                              ([1.0, -1.0, 0.0], [15.0, -15.0, 0.0])])
def test_actions_scaled_and_clipped_per_axis(action, expected):
    np.testing.assert_allclose(scale_action(np.array(action), 15.0), expected)


def test_nan_action_rejected():
    with pytest.raises(ValueError, match="action must be finite"):
        scale_action(np.array([np.nan, 0.0, 0.0]), 15.0)
