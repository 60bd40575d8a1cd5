"""Forests of vertical cylinders (Sec. II-B "Domain randomization", Fig. 3).

Training, validation and evaluation forests come from disjoint seed streams, so a policy is
never evaluated in a forest it was trained in.
"""

from __future__ import annotations

import os
import tempfile
from dataclasses import dataclass
from enum import IntEnum
from pathlib import Path

import numpy as np

from replicate.world.config import WorldConfig, check_range


class Stream(IntEnum):
    """Independent seed streams: forests of one never appear in another."""

    TRAIN = 0
    VALIDATION = 1
    EVALUATION = 2


@dataclass(frozen=True)
class Forests:
    """A set of forest configurations of equal size."""

    centers: np.ndarray
    """(n_forests, n_cylinders, 2) cylinder axes (x, y), m"""
    radii: np.ndarray
    """(n_forests, n_cylinders) cylinder radii, m"""
    length: float
    """map length the forests were drawn for, m"""

    def __len__(self) -> int:
        return len(self.radii)

    def save(self, path: str | os.PathLike) -> None:
        """Write to ``path`` (.npz) atomically, so an interrupted run leaves no half-written file.

        :param path: destination file
        """
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(dir=path.parent, suffix=".npz", delete=False) as tmp:
            np.savez(tmp, centers=self.centers, radii=self.radii, length=self.length)
        os.replace(tmp.name, path)

    @classmethod
    def load(cls, path: str | os.PathLike) -> "Forests":
        """Read forests written by :meth:`save`.

        :param path: an .npz file
        :return: the forests
        """
        with np.load(path) as data:
            return cls(data["centers"], data["radii"], float(data["length"]))


def generate_forests(config: WorldConfig, n_forests: int, seed: int, stream: Stream) -> Forests:
    """Draw ``n_forests`` forests: cylinder axes uniform over the obstacle zone, radii uniform.

    Forest ``i`` of a stream depends only on (seed, stream, i), so asking for more forests
    never changes the first ones.

    :param config: map size, density and radius range
    :param n_forests: how many forests
    :param seed: base seed
    :param stream: which disjoint stream (training, validation, evaluation)
    :return: the forests
    """
    check_range("n_forests", n_forests, 1)
    m = config.n_cylinders
    low, high = config.radius_range
    half_width = config.width / 2
    centers = np.empty((n_forests, m, 2))
    radii = np.empty((n_forests, m))
    for i in range(n_forests):
        rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(int(stream), i)))
        centers[i, :, 0] = rng.uniform(config.obstacle_start, config.length, m)
        centers[i, :, 1] = rng.uniform(-half_width, half_width, m)
        radii[i] = rng.uniform(low, high, m)
    return Forests(centers, radii, config.length)
