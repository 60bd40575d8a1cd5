"""What the probes share: the evaluate stage's world and episodes for a policy, and train-then-score."""

import dataclasses
import json
from pathlib import Path

import numpy as np

from replicate import paths
from replicate.cli import _worlds, set_threads
from replicate.config import Params, load_params
from replicate.evaluation.evaluate import evaluate_policy
from replicate.policies import Policy, load_policy
from replicate.training.ppo import PPORun, train_ppo
from replicate.world.config import WorldConfig
from replicate.world.forest import Forests
from replicate.world.swarm import SwarmWorld


def parse(default, text: str):
    """``text`` as the type of ``default`` (int, float, bool, or a list of ints as ``128,128``)."""
    if isinstance(default, list):
        return [int(x) for x in text.split(",")]
    if isinstance(default, bool):
        return {"true": True, "false": False}[text.lower()]
    return type(default)(text)


def evaluation_world(policy: Policy) -> tuple[WorldConfig, Forests]:
    """The evaluate stage's world and forests for ``policy``."""
    forests = Forests.load(paths.forests_file("evaluation"))
    return WorldConfig(speed=policy.speed, length=forests.length, **policy.interface), forests


def evaluation_swarms(params: Params, policy: Policy) -> tuple[WorldConfig, SwarmWorld]:
    """The evaluate stage's episodes for ``policy`` (its forests and seed), reset and ready to fly.

    Episode k flies forest k, so re-flying them reproduces the stage's outcomes drone by drone.
    """
    config, forests = evaluation_world(policy)
    episodes = params.evaluate.episodes
    world = SwarmWorld(config, forests, episodes, seed=params.seed, respawn=False)
    world.reset(forest_index=np.arange(episodes) % len(forests))
    return config, world


def nearest_neighbour(position: np.ndarray, alive: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per drone: distance to its nearest flying neighbour (inf if none) and the horizontal unit
    vector away from it: (E, N), (E, N, 2)."""
    rel = position[:, :, None] - position[:, None]  # rel[e, i, j] = p_i - p_j
    d = np.linalg.norm(rel, axis=-1)
    both = alive[:, :, None] & alive[:, None]
    d = np.where(both & ~np.eye(position.shape[1], dtype=bool), d, np.inf)
    j = d.argmin(axis=2)
    away = np.take_along_axis(rel[..., :2], j[:, :, None, None], axis=2)[:, :, 0]
    away /= np.maximum(np.linalg.norm(away, axis=-1, keepdims=True), 1e-9)
    return d.min(axis=2), away


def hit_cylinder(world: SwarmWorld, e: int, p: np.ndarray) -> int:
    """The cylinder a drone that crashed at ``p`` hit in episode ``e``: the nearest surface."""
    return int(np.argmin(np.hypot(*(world.centers[e] - p[:2]).T) - world.radii[e]))


def refly_evaluation(policy_path: str) -> tuple[Params, Policy, WorldConfig, SwarmWorld]:
    """Load the policy at ``policy_path`` (1 torch thread) and set up its evaluate-stage episodes.

    :return: the params, the policy, its world's config and the reset world (``evaluation_swarms``)
    """
    set_threads(1)
    params = load_params("params.yaml")
    policy = load_policy(policy_path)
    return (params, policy, *evaluation_swarms(params, policy))


def train_and_score(params: Params, run: PPORun, speed: float, out: Path, fingerprint: str,
                    world: dict | None = None) -> None:
    """Train ``run`` at ``speed`` (resumable in ``out/checkpoint``), then score it as evaluate@v.
    Writes curve.csv, record.json, policy/ and eval.json to ``out``.

    :param world: WorldConfig fields that both the training and the evaluation world override
    """
    out.mkdir(parents=True, exist_ok=True)
    train_config, eval_config = (dataclasses.replace(c, **(world or {}))
                                 for c in _worlds(params, speed))
    forests = Forests.load(paths.forests_file("train"))
    policy, curve, record = train_ppo(run, train_config, forests, out / "checkpoint", fingerprint)
    paths.write_csv(out / "curve.csv", curve)
    paths.write_json(out / "record.json", record)
    policy.meta.update(world or {})  # so the saved policy says which world it needs
    policy.save(out / "policy")
    save_score(params, policy, eval_config, out / "eval.json")


def score(params: Params, policy: Policy, config: WorldConfig) -> dict:
    """Fly ``policy`` as evaluate@v does (its forests, episodes and seed); return the metrics."""
    return evaluate_policy(policy, config, Forests.load(paths.forests_file("evaluation")),
                           params.evaluate.episodes, seed=params.seed, progress=False).metrics()


def save_score(params: Params, policy: Policy, config: WorldConfig, path: Path) -> None:
    """:func:`score`, written to ``path`` and printed."""
    metrics = score(params, policy, config)
    paths.write_json(path, metrics)
    print(json.dumps(metrics))


def print_x_histogram(label: str, x: np.ndarray, length: float) -> None:
    """Print how many of the events at ``x`` fall in each 5 m band of a ``length`` m course."""
    edges = np.arange(0, length + 5, 5)
    counts, _ = np.histogram(x, edges)
    print(f"{label}: " + ", ".join(f"{lo:g}-{hi:g}: {c}" for lo, hi, c
                                   in zip(edges[:-1], edges[1:], counts)))
