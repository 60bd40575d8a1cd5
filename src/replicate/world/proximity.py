"""Proximity queries: swept collisions, the closest cylinders (o_obs) and drone-drone distances."""

from __future__ import annotations

import math

import numba
import numpy as np


def sort_by_x(centers: np.ndarray, radii: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Order each forest's cylinders by x, as :func:`query_cylinders` needs.

    :param centers: (..., M, 2) cylinder axes
    :param radii: (..., M) radii
    :return: both, reordered
    """
    order = np.argsort(centers[..., 0], axis=-1, kind="stable")
    return (np.take_along_axis(centers, order[..., None], axis=-2),
            np.take_along_axis(radii, order, axis=-1))


def query_cylinders(start: np.ndarray, end: np.ndarray, centers: np.ndarray, radii: np.ndarray,
                    drone_radius: float, k: int, sensing_range: float):
    """Collisions along each drone's step and the ``k`` cylinders closest to where it ends.

    A drone hits a cylinder if the horizontal segment from ``start`` to ``end`` passes within
    ``radius + drone_radius`` of its axis, so nothing tunnels through at 15 m/s (0.3 m a step).

    :param start: (E, N, 3) positions before the step
    :param end: (E, N, 3) positions after the step
    :param centers: (E, M, 2) cylinder axes, sorted by x within each env (see :func:`sort_by_x`)
    :param radii: (E, M) cylinder radii, in the same order
    :param drone_radius: drone collision radius, m
    :param k: how many closest cylinders to report
    :param sensing_range: cylinders whose axis is farther are reported at [range, range]
    :return: ``hit`` (E, N) bool; ``relative`` (E, N, k, 2) axis minus drone, nearest first
        (by axis distance); ``radius`` (E, N, k), 0 where the forest has fewer than k; and
        ``surface`` (E, N, k) horizontal distance from the drone's centre to the surface (inf
        where missing)
    """
    e, n = start.shape[:2]
    hit = np.zeros((e, n), dtype=np.bool_)
    relative = np.empty((e, n, k, 2))
    radius = np.empty((e, n, k))
    surface = np.empty((e, n, k))
    _cylinder_kernel(start, end, centers, radii, drone_radius, sensing_range, hit, relative,
                     radius, surface)
    return hit, relative, radius, surface


@numba.njit(cache=True, parallel=True)
def _cylinder_kernel(start, end, centers, radii, drone_radius, sensing_range, hit, relative,
                     radius, surface):
    n_env, n_drone, k = relative.shape[:3]
    m = radii.shape[1]
    max_reach = (radii.max() if radii.size else 0.0) + drone_radius
    for e in numba.prange(n_env):
        best = np.empty(k)
        best_j = np.empty(k, dtype=np.int64)
        xs = centers[e, :, 0]
        for i in range(n_drone):
            x0, y0 = start[e, i, 0], start[e, i, 1]
            x1, y1 = end[e, i, 0], end[e, i, 1]
            sx, sy = x1 - x0, y1 - y0
            seg2 = sx * sx + sy * sy
            inv_seg2 = 1.0 / seg2 if seg2 > 0 else 0.0
            near2 = (max_reach + math.sqrt(seg2)) ** 2  # beyond this no hit is possible
            best[:] = np.inf
            best_j[:] = -1
            # Walk outwards in x from the drone (centers are sorted by x) until no cylinder
            # left or right can be among the k closest or touch the swept segment.
            right = np.searchsorted(xs, x1)
            left = right - 1
            while left >= 0 or right < m:
                gap_left = x1 - xs[left] if left >= 0 else np.inf
                gap_right = xs[right] - x1 if right < m else np.inf
                if gap_left <= gap_right:
                    j, gap = left, gap_left
                    left -= 1
                else:
                    j, gap = right, gap_right
                    right += 1
                if gap * gap >= max(best[k - 1], near2):
                    break
                cx, cy = centers[e, j, 0], centers[e, j, 1]
                d2 = (cx - x1) * (cx - x1) + (cy - y1) * (cy - y1)
                if d2 < near2:
                    # Closest point of the swept segment to the axis.
                    s = min(max(((cx - x0) * sx + (cy - y0) * sy) * inv_seg2, 0.0), 1.0)
                    qx, qy = x0 + s * sx - cx, y0 + s * sy - cy
                    reach = radii[e, j] + drone_radius
                    if qx * qx + qy * qy < reach * reach:
                        hit[e, i] = True
                if d2 < best[k - 1]:  # insertion into the sorted k best
                    slot = k - 1
                    while slot > 0 and best[slot - 1] > d2:
                        best[slot] = best[slot - 1]
                        best_j[slot] = best_j[slot - 1]
                        slot -= 1
                    best[slot] = d2
                    best_j[slot] = j
            for slot in range(k):
                j = best_j[slot]
                if j < 0:
                    relative[e, i, slot, 0] = sensing_range
                    relative[e, i, slot, 1] = sensing_range
                    radius[e, i, slot] = 0.0
                    surface[e, i, slot] = np.inf
                    continue
                dist = math.sqrt(best[slot])
                radius[e, i, slot] = radii[e, j]
                surface[e, i, slot] = dist - radii[e, j]
                if dist > sensing_range:
                    relative[e, i, slot, 0] = sensing_range
                    relative[e, i, slot, 1] = sensing_range
                else:
                    relative[e, i, slot, 0] = centers[e, j, 0] - x1
                    relative[e, i, slot, 1] = centers[e, j, 1] - y1


def query_drones(start: np.ndarray, end: np.ndarray, flying: np.ndarray, drone_radius: float):
    """Distances between drones after the step, and swept drone-drone collisions.

    Two drones collide if, moving straight and simultaneously over the step, their centres come
    closer than ``2 * drone_radius``. Removed drones (not flying) collide with nobody.

    :param start: (E, N, 3) positions before the step
    :param end: (E, N, 3) positions after the step
    :param flying: (E, N) which drones are in the world
    :param drone_radius: drone collision radius, m
    :return: ``distance`` (E, N, N-1) centre distance to each other drone, in index order, and
        ``hit`` (E, N) bool
    """
    e, n = start.shape[:2]
    distance = np.empty((e, n, max(n - 1, 0)))
    hit = np.zeros((e, n), dtype=np.bool_)
    _drone_kernel(start, end, flying, 2 * drone_radius, distance, hit)
    return distance, hit


@numba.njit(cache=True)
def _drone_kernel(start, end, flying, min_distance, distance, hit):
    n_env, n_drone = flying.shape
    for e in range(n_env):
        for i in range(n_drone):
            slot = 0
            for k in range(n_drone):
                if k == i:
                    continue
                r2 = m2 = dot = 0.0
                for axis in range(3):
                    r0 = start[e, k, axis] - start[e, i, axis]
                    motion = (end[e, k, axis] - end[e, i, axis]) - r0
                    r2 += r0 * r0
                    m2 += motion * motion
                    dot += r0 * motion
                # Closest approach of the relative motion within the step: s in [0, 1].
                s = 0.0 if m2 == 0 else min(max(-dot / m2, 0.0), 1.0)
                closest2 = r2 + 2 * s * dot + s * s * m2
                if flying[e, i] and flying[e, k] and closest2 < min_distance * min_distance:
                    hit[e, i] = True
                distance[e, i, slot] = math.sqrt(max(r2 + 2 * dot + m2, 0.0))
                slot += 1
