"""The student's depth camera and its min-pooled features (Sec. II-C, Fig. 4).

Conventions: a level pinhole camera at the drone's position with the drone's yaw; body frame
x forward, y left, z up; pixel (row v, column u) looks along (1, -(u + 0.5 - W/2)/f,
-(v + 0.5 - H/2)/f) in the body frame, so row 0 is the top and column 0 the left. A pixel
holds the z-depth (distance along the optical axis) of the first hit among the ground z = 0
and the cylinders, clipped to ``max_depth``.

:func:`depth_features` gives the min-pooled image without rendering it. With a level camera
and vertical cylinders, a cylinder seen in column u has one z-depth t(u) in every row, and it
is visible in row v only while the ray is still below its top, i.e. ``t(u) <= T(v)``; the
ground's z-depth depends on the row alone. So a 10 × 10 block's minimum is
``min(ground(last row), m if m <= T(last row))`` with ``m`` the smallest cylinder z-depth over
the block's columns: one pass over the columns of the cylinders near the camera.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from replicate.world.config import CameraConfig

CYLINDER_HEIGHT = 12.0
_DEFAULT_CAMERA = CameraConfig()


def _camera(overrides: dict) -> CameraConfig:
    return CameraConfig(**overrides) if overrides else _DEFAULT_CAMERA


def _check_scene(positions: np.ndarray, centers: np.ndarray, radii: np.ndarray,
                 cylinder_height: float) -> None:
    if centers.ndim != 2 or centers.shape[-1] != 2 or radii.shape != centers.shape[:-1]:
        raise ValueError(f"centers must be (M, 2) and radii (M,), got {centers.shape} and {radii.shape}")
    z = positions[..., 2]
    if np.any(~np.isfinite(positions)) or np.any((z < 0) | (z > cylinder_height)):
        raise ValueError(f"camera z must be in [0, {cylinder_height:g}] (and finite), got {z}")


def render_depth(position, yaw: float, centers, radii, cylinder_height: float = CYLINDER_HEIGHT,
                 **camera) -> np.ndarray:
    """Render the full depth image by casting one ray per pixel.

    :param position: camera position (x, y, z), m
    :param yaw: camera yaw, rad
    :param centers: (M, 2) cylinder axes, m
    :param radii: (M,) cylinder radii, m
    :param cylinder_height: height of every cylinder, m
    :param camera: overrides of :class:`CameraConfig` fields (width, height, vfov_deg, ...)
    :return: float32 [height, width] z-depth image, m
    """
    cam = _camera(camera)
    position = np.asarray(position, dtype=np.float64)
    centers = np.asarray(centers, dtype=np.float64).reshape(-1, 2)
    radii = np.asarray(radii, dtype=np.float64).reshape(-1)
    _check_scene(position, centers, radii, cylinder_height)
    f = cam.focal
    lateral = -(np.arange(cam.width) + 0.5 - cam.width / 2) / f  # y_body per metre of depth
    vertical = -(np.arange(cam.height) + 0.5 - cam.height / 2) / f  # z_body per metre of depth
    pz = position[2]

    with np.errstate(divide="ignore"):
        ground = np.where(vertical < 0, pz / -vertical, np.inf)  # per row
    depth = np.broadcast_to(ground[:, None], (cam.height, cam.width)).copy()

    # Cylinder axes in the body frame; drop those wholly behind or beyond max_depth.
    c, s = math.cos(yaw), math.sin(yaw)
    rel = centers - position[:2]
    bx = c * rel[:, 0] + s * rel[:, 1]
    by = -s * rel[:, 0] + c * rel[:, 1]
    keep = (bx + radii > 0) & (bx - radii < cam.max_depth) & (bx**2 + by**2 > radii**2)
    bx, by, r = bx[keep, None], by[keep, None], radii[keep, None]
    # Ray (t, t*lateral) meets the circle: (1+l^2) t^2 - 2 t (bx + l by) + |b|^2 - r^2 = 0.
    a = 1 + lateral**2
    half_b = bx + lateral * by
    disc = half_b**2 - a * (bx**2 + by**2 - r**2)
    with np.errstate(invalid="ignore"):
        t = (half_b - np.sqrt(disc)) / a  # (K, W): z-depth of the first hit per column
    t = np.where((disc >= 0) & (t > 0), t, np.inf)
    z_hit = pz + t[:, None, :] * vertical[None, :, None]  # (K, H, W)
    visible = (z_hit >= 0) & (z_hit <= cylinder_height)
    if len(t):
        depth = np.minimum(depth, np.where(visible, t[:, None, :], np.inf).min(axis=0))
    return np.minimum(depth, cam.max_depth).astype(np.float32)


def minpool_depth(depth, pool: int = 10) -> np.ndarray:
    """Min-pool a depth image over ``pool`` × ``pool`` blocks (Sec. II-C).

    :param depth: [H, W] (or [..., H, W]) depth image
    :param pool: block size; must divide H and W
    :return: float32 [H/pool, W/pool] image of block minima
    """
    depth = np.asarray(depth)
    h, w = depth.shape[-2:]
    if pool < 1 or h % pool or w % pool:
        raise ValueError(f"pool must be a positive divisor of the image size {h} x {w}, got {pool}")
    blocks = depth.reshape(*depth.shape[:-2], h // pool, pool, w // pool, pool)
    return blocks.min(axis=(-3, -1)).astype(np.float32)


def depth_features(positions, yaws, centers, radii, cylinder_height: float = CYLINDER_HEIGHT,
                   **camera) -> np.ndarray:
    """Min-pooled depth images of N cameras in one forest, without rendering the images.

    Equal to ``minpool_depth(render_depth(...))`` per camera.

    :param positions: (N, 3) camera positions, m
    :param yaws: (N,) camera yaws, rad
    :param centers: (M, 2) cylinder axes, m
    :param radii: (M,) cylinder radii, m
    :param cylinder_height: height of every cylinder, m
    :param camera: overrides of :class:`CameraConfig` fields
    :return: float32 [N, H/pool, W/pool] features, m
    """
    cam = _camera(camera)
    positions = np.asarray(positions, dtype=np.float64).reshape(-1, 3)
    yaws = np.asarray(yaws, dtype=np.float64).reshape(-1)
    centers = np.asarray(centers, dtype=np.float64).reshape(-1, 2)
    radii = np.asarray(radii, dtype=np.float64).reshape(-1)
    _check_scene(positions, centers, radii, cylinder_height)
    out = depth_features_batched(positions[None], yaws[None], centers[None], radii[None], cam,
                                 cylinder_height)
    return out[0]


def depth_features_batched(positions: np.ndarray, yaws: np.ndarray, centers: np.ndarray,
                           radii: np.ndarray, camera: CameraConfig = _DEFAULT_CAMERA,
                           cylinder_height: float = CYLINDER_HEIGHT) -> np.ndarray:
    """:func:`depth_features` for E forests at once, without input checks (the env's hot path).

    :param positions: (E, N, 3) float64 camera positions
    :param yaws: (E, N) float64 yaws
    :param centers: (E, M, 2) float64 cylinder axes
    :param radii: (E, M) float64 radii
    :param camera: the camera
    :param cylinder_height: height of every cylinder, m
    :return: float32 [E, N, H/pool, W/pool]
    """
    rows, cols = camera.pooled_shape
    out = np.empty(positions.shape[:2] + (rows, cols), dtype=np.float32)
    _features_kernel(positions, yaws, centers, radii, camera.width, camera.height, camera.focal,
                     camera.pool, camera.max_depth, cylinder_height, out)
    return out


@numba.njit(cache=True, parallel=True)
def _features_kernel(positions, yaws, centers, radii, width, height, focal, pool, max_depth,
                     cylinder_height, out):
    n_env, n_cam = positions.shape[:2]
    rows, cols = height // pool, width // pool
    half_fov = math.atan(0.5 * width / focal)
    for e in numba.prange(n_env):
        column_min = np.empty(cols)
        for i in range(n_cam):
            px, py, pz = positions[e, i, 0], positions[e, i, 1], positions[e, i, 2]
            c, s = math.cos(yaws[e, i]), math.sin(yaws[e, i])
            column_min[:] = np.inf
            for j in range(radii.shape[1]):
                r = radii[e, j]
                dx, dy = centers[e, j, 0] - px, centers[e, j, 1] - py
                bx, by = c * dx + s * dy, -s * dx + c * dy
                dist2 = bx * bx + by * by
                if bx + r <= 0 or bx - r >= max_depth or dist2 <= r * r:
                    continue
                # Columns whose ray may meet the circle: its angular extent, widened by one.
                centre_angle = math.atan2(by, bx)
                half_angle = math.asin(r / math.sqrt(dist2))
                lo_angle = max(centre_angle - half_angle, -half_fov)
                hi_angle = min(centre_angle + half_angle, half_fov)
                if lo_angle > hi_angle:
                    continue
                u_lo = max(int(math.floor(0.5 * width - focal * math.tan(hi_angle) - 0.5)) - 1, 0)
                u_hi = min(int(math.ceil(0.5 * width - focal * math.tan(lo_angle) - 0.5)) + 1,
                           width - 1)
                for u in range(u_lo, u_hi + 1):
                    lateral = -(u + 0.5 - 0.5 * width) / focal
                    a = 1.0 + lateral * lateral
                    half_b = bx + lateral * by
                    disc = half_b * half_b - a * (dist2 - r * r)
                    if disc < 0:
                        continue
                    t = (half_b - math.sqrt(disc)) / a
                    if t > 0 and t < column_min[u // pool]:
                        column_min[u // pool] = t
            for R in range(rows):
                vertical = -((R + 1) * pool - 1 + 0.5 - 0.5 * height) / focal  # block's last row
                ground = pz / -vertical if vertical < 0 else np.inf
                top = (cylinder_height - pz) / vertical if vertical > 0 else np.inf
                for C in range(cols):
                    d = min(ground, max_depth)
                    if column_min[C] <= top and column_min[C] < d:
                        d = column_min[C]
                    out[e, i, R, C] = d
