"""The depth camera against an independent per-pixel ray caster."""

import math

import numpy as np
import pytest

from replicate import depth_features, minpool_depth, render_depth

F = 60 / math.tan(math.radians(35))


def brute_force_depth(position, yaw, centers, radii, width=160, height=120, max_depth=10.0,
                      top=12.0):
    """Cast a unit-length world-frame ray per pixel; convert the hit distance to z-depth."""
    px, py, pz = position
    out = np.full((height, width), max_depth)
    fwd = np.array([math.cos(yaw), math.sin(yaw), 0.0])
    left = np.array([-math.sin(yaw), math.cos(yaw), 0.0])
    up = np.array([0.0, 0.0, 1.0])
    for v in range(height):
        for u in range(width):
            d = fwd - (u + 0.5 - width / 2) / F * left - (v + 0.5 - height / 2) / F * up
            d = d / np.linalg.norm(d)
            best = math.inf
            if d[2] < 0:
                best = pz / -d[2]
            for (cx, cy), r in zip(centers, radii):
                ox, oy = px - cx, py - cy
                a = d[0] ** 2 + d[1] ** 2
                b = ox * d[0] + oy * d[1]
                c = ox**2 + oy**2 - r**2
                disc = b * b - a * c
                if a == 0 or disc < 0 or c <= 0:
                    continue
                s = (-b - math.sqrt(disc)) / a
                if 0 < s < best and 0 <= pz + s * d[2] <= top:
                    best = s
            out[v, u] = min(best * np.dot(d, fwd), max_depth)  # z-depth along the optical axis
    return out


SCENES = {
    "ground only": ((0, 0, 2.0), 0.3, np.zeros((0, 2)), np.zeros(0)),
    "cylinder ahead": ((0, 0, 5.0), 0.0, [[6.0, 0.0]], [0.5]),
    "cylinder at an angle": ((1, 2, 3.0), 0.4, [[5.0, 5.5]], [0.8]),
    "occluded cylinders": ((0, 0, 4.0), 0.0, [[3.0, 0.2], [6.0, 0.0], [7.0, -0.5]], [0.6, 1.0, 0.7]),
    "ray over a top": ((0, 0, 11.5), 0.0, [[8.0, 0.0]], [1.0]),
    "nothing in range": ((0, 0, 12.0), 1.0, [[30.0, 0.0]], [1.0]),
}


@pytest.mark.parametrize("scene", SCENES.values(), ids=SCENES.keys())
def test_render_matches_brute_force(scene):
    position, yaw, centers, radii = scene
    expected = brute_force_depth(position, yaw, np.asarray(centers), np.asarray(radii))
    np.testing.assert_allclose(render_depth(position, yaw, centers, radii), expected, atol=1e-4)


def test_cylinder_ahead_hand_values():
    depth = render_depth((0, 0, 5.0), 0.0, [[6.0, 0.0]], [0.5])
    # Column 79 looks along (1, 0.5/f): solve (1 + l^2) t^2 - 12 t + 36 - 0.25 = 0.
    lateral = 0.5 / F
    t = (6 - math.sqrt(36 - (1 + lateral**2) * (36 - 0.25))) / (1 + lateral**2)
    assert depth[60, 79] == pytest.approx(t, abs=1e-5)
    assert t == pytest.approx(5.501, abs=1e-3)  # just behind the surface point 5.5 m ahead
    assert depth[0, 0] == pytest.approx(10.0)  # top-left: sky


def test_ray_passes_over_top():
    # From z = 11.5 the upper rows see over a 12 m cylinder 7 m ahead; lower rows hit it.
    depth = render_depth((0, 0, 11.5), 0.0, [[8.0, 0.0]], [1.0])
    assert depth[0, 80] == pytest.approx(10.0)
    assert depth[59, 80] == pytest.approx(7.0, abs=1e-3)


def test_nothing_in_range_reads_max_depth():
    assert np.all(render_depth((0, 0, 12.0), 1.0, [[30.0, 0.0]], [1.0]) == 10.0)


def test_ground_depth_depends_on_row_only():
    depth = render_depth((0, 0, 2.0), 0.3, np.zeros((0, 2)), np.zeros(0))
    v = 119
    assert depth[v, 17] == pytest.approx(2.0 / ((v + 0.5 - 60) / F), rel=1e-5)
    assert np.all(depth[:60] == 10.0)  # above the horizon


def test_minpool_takes_block_minimum(rng):
    image = rng.uniform(0, 10, (120, 160))
    pooled = minpool_depth(image)
    assert pooled.shape == (12, 16)
    assert pooled[3, 7] == pytest.approx(image[30:40, 70:80].min())


def test_features_equal_pooled_render_on_random_scenes(rng, forests):
    positions = np.column_stack([rng.uniform(0, 80, 40), rng.uniform(-10, 10, 40),
                                 rng.uniform(0.05, 11.95, 40)])
    yaws = rng.uniform(-math.pi, math.pi, 40)
    centers, radii = forests.centers[0], forests.radii[0]
    fast = depth_features(positions, yaws, centers, radii)
    for i in range(40):
        pooled = minpool_depth(render_depth(positions[i], yaws[i], centers, radii))
        np.testing.assert_allclose(fast[i], pooled, atol=1e-4)


def test_camera_overrides():
    depth = render_depth((0, 0, 2.0), 0.0, np.zeros((0, 2)), np.zeros(0), width=80, height=60, pool=5)
    assert depth.shape == (60, 80)
    feats = depth_features([(0, 0, 2.0)], [0.0], np.zeros((0, 2)), np.zeros(0), width=80,
                           height=60, pool=5)
    np.testing.assert_allclose(feats[0], minpool_depth(depth, 5), atol=1e-4)


@pytest.mark.parametrize("kwargs, match", [({"width": 165}, "pool"), ({"vfov_deg": 0}, "vfov_deg"),
                                           ({"max_depth": -1}, "max_depth")])
def test_bad_camera_rejected(kwargs, match):
    with pytest.raises(ValueError, match=match):
        render_depth((0, 0, 2.0), 0.0, np.zeros((0, 2)), np.zeros(0), **kwargs)
