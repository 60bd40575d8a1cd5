"""Small drawing helpers shared by the figure notebooks in notebooks/."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.collections import LineCollection
from matplotlib.patches import Circle, Rectangle

from replicate.paths import trajectory_file
from replicate.world.swarm import Outcome


def repo_root() -> Path:
    """The repository root, from the root itself or from notebooks/ (as Jupyter starts there)."""
    here = Path.cwd()
    return here if (here / "dvc.yaml").exists() else here.parent


def save(fig, name: str) -> Path:
    """Save ``fig`` as reports/figures/<name>.png and return the path."""
    out = repo_root() / "reports" / "figures" / f"{name}.png"
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=130, bbox_inches="tight")
    return out


def speeds_with(path_of, *args) -> list[float]:
    """The speeds of params.yaml whose file ``path_of(*args, speed)`` exists: the notebooks
    draw the speeds trained so far.

    :param path_of: a function of replicate.paths, e.g. ``trajectory_file``
    :param args: its arguments before the speed, e.g. ``"student"``
    :return: those speeds, in params.yaml's order
    """
    import yaml

    root = repo_root()
    speeds = yaml.safe_load((root / "params.yaml").read_text())["speeds"]
    found = [float(v) for v in speeds if (root / path_of(*args, float(v))).exists()]
    if not found:
        raise FileNotFoundError(f"no {path_of.__name__} for any speed in params.yaml: run `dvc repro`")
    return found


def load_trajectories(kind: str, speed: float) -> dict:
    """The trajectories the evaluate stage kept for ``kind`` at ``speed``."""
    with np.load(repo_root() / trajectory_file(kind, speed)) as data:
        return dict(data)


def draw_forest(ax, centers: np.ndarray, radii: np.ndarray, length: float, width: float = 20.0,
                goal_margin: float = 1.0) -> None:
    """Top view of a forest: cylinders, map outline, goal line."""
    ax.add_patch(Rectangle((0, -width / 2), length, width, fill=False, lw=1, color="k"))
    for (x, y), r in zip(centers, radii):
        ax.add_patch(Circle((x, y), r, color="0.35", alpha=0.8, lw=0))
    ax.axvline(length - goal_margin, color="tab:green", ls="--", lw=1)
    ax.set_xlim(-1, length + 1)
    ax.set_ylim(-width / 2 - 1, width / 2 + 1)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")


def flown(traj: dict, episode: int, drone: int) -> np.ndarray:
    """The steps where ``drone`` of ``episode`` was flying."""
    return traj["flying"][:, episode, drone]


def draw_paths(ax, traj: dict, episode: int, axes=(0, 1), vmax: float | None = None, cmap="viridis"):
    """Each drone's path in the plane ``axes`` (0 x, 1 y, 2 z), coloured by v_x.

    :return: the last LineCollection (for a colour bar)
    """
    vmax = vmax or float(np.nanmax(traj["vx"][:, episode])) or 1.0
    lines = None
    for drone in range(traj["position"].shape[2]):
        mask = flown(traj, episode, drone)
        p = traj["position"][mask, episode, drone][:, list(axes)]
        if len(p) < 2:
            continue
        segments = np.stack([p[:-1], p[1:]], axis=1)
        lines = LineCollection(segments, cmap=cmap, norm=None, linewidths=1.6)
        lines.set_array(traj["vx"][mask, episode, drone][1:])
        lines.set_clim(0, vmax)
        ax.add_collection(lines)
        ax.plot(*p[-1], "o" if traj["outcome"][episode, drone] == Outcome.GOAL else "x", color="k", ms=4)
    return lines
