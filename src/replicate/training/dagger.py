"""The paper's custom DAgger (Alg. 1): roll out a blend of teacher and student, label with the
teacher, aggregate, retrain the student, keep the best on the validation forests
(the latest of tied bests)."""

from __future__ import annotations

import copy
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from tqdm import tqdm

from replicate.config import DaggerParams
from replicate.evaluation.evaluate import evaluate_policy
from replicate.paths import atomic_folder
from replicate.policies import Policy
from replicate.world.config import WorldConfig
from replicate.world.forest import Forests
from replicate.world.swarm import SwarmWorld


@dataclass
class DaggerData:
    """The aggregated dataset D: raw student observations and the teacher's actions."""

    obs: np.ndarray
    """(capacity, student observation) float32"""
    labels: np.ndarray
    """(capacity, 3) float32"""
    size: int = 0

    def add(self, obs: np.ndarray, labels: np.ndarray) -> None:
        n = len(obs)
        self.obs[self.size:self.size + n] = obs
        self.labels[self.size:self.size + n] = labels
        self.size += n


def collect(world: SwarmWorld, teacher: Policy, student: Policy, weight: float, horizon: int):
    """Alg. 1 lines 6-8: T steps of a_t = w a_teacher + (1 - w) a_student, teacher-labelled.

    Every drone yields ``horizon`` samples: a drone that crashes starts again at the line, and
    a swarm whose clock reaches the time limit gets a new forest, as in the teacher's VecEnv.

    :param weight: beta^i
    :return: student observations (T * E * N, 216) and teacher actions (T * E * N, 3)
    """
    world.reset()
    obs, labels = [], []
    for _ in range(horizon):
        student_obs = world.student_observation()
        teacher_action = teacher.act(world.teacher_observation())
        action = weight * teacher_action + (1 - weight) * student.act(student_obs)
        obs.append(student_obs.reshape(-1, student_obs.shape[-1]))
        labels.append(teacher_action.reshape(-1, 3))
        result = world.step(action)
        world.restart(result.terminated | result.truncated)
    return np.concatenate(obs), np.concatenate(labels)


def train_on(student: Policy, optimizer: torch.optim.Optimizer, data: DaggerData, steps: int,
             batch_size: int, rng: np.random.Generator) -> float:
    """Alg. 1 line 10 with a bounded budget: ``steps`` minibatches drawn uniformly from D.

    :return: mean L2 loss (Eq. 6) over the steps
    """
    student.net.train()
    losses = []
    for _ in range(steps):
        idx = rng.integers(data.size, size=min(batch_size, data.size))
        x = torch.as_tensor(student.normalization(data.obs[idx]))
        y = torch.as_tensor(data.labels[idx])
        loss = ((student.net(x) - y) ** 2).sum(dim=1).mean()  # Eq. (6)
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
        losses.append(loss.item())
    student.net.eval()
    return float(np.mean(losses))


def run_dagger(teacher: Policy, student: Policy, params: DaggerParams, beta: float,
               config: WorldConfig, train_forests: Forests, validation_config: WorldConfig,
               validation_forests: Forests, seed: int, checkpoint: Path,
               fingerprint: str) -> tuple[Policy, list[dict], dict]:
    """Alg. 1 from line 4; resumes from ``checkpoint`` when its fingerprint matches.

    :param teacher: the trained teacher
    :param student: the pre-trained student (its normalisation stays fixed)
    :param params: iterations, horizon, gradient budget, validation schedule
    :param beta: mixing coefficient
    :param config: the training world
    :param train_forests: forests for the rollouts
    :param validation_config: the validation world (45 m map)
    :param validation_forests: forests for "best on validation"
    :param seed: seed of rollouts and minibatches
    :param checkpoint: folder of the resumable state
    :param fingerprint: identifies the settings
    :return: best student, curve rows, record
    """
    teacher.check_world(config)
    student.check_world(config)
    world = SwarmWorld(config, train_forests, params.n_envs, seed=seed, respawn=True)
    per_iteration = params.horizon * params.n_envs * config.n_drones
    capacity = params.iterations * per_iteration
    dim = student.meta["obs_dim"]
    data = DaggerData(np.zeros((capacity, dim), np.float32), np.zeros((capacity, 3), np.float32))
    student = copy.deepcopy(student)
    optimizer = torch.optim.Adam(student.net.parameters(), lr=params.learning_rate)
    rng = np.random.default_rng(seed)
    curve: list[dict] = []
    best_state, best_score, best_iteration = copy.deepcopy(student.net.state_dict()), -1.0, 0
    start, wall_before = 1, 0.0

    state = _load(checkpoint, fingerprint)
    if state is not None:
        student.net.load_state_dict(state["net"])
        optimizer.load_state_dict(state["optimizer"])
        best_state, best_score = state["best_net"], state["best_score"]
        best_iteration, curve, wall_before = state["best_iteration"], state["curve"], state["wall"]
        data.size = state["size"]
        data.obs[:data.size], data.labels[:data.size] = state["obs"], state["labels"]
        rng.bit_generator.state, world.rng.bit_generator.state = state["rng"], state["world_rng"]
        start = state["iteration"] + 1
        tqdm.write(f"dagger: resuming after iteration {state['iteration']}")

    started = time.monotonic()
    wall = lambda: wall_before + time.monotonic() - started
    for i in tqdm(range(start, params.iterations + 1), desc="dagger", initial=start - 1,
                  total=params.iterations, mininterval=5):
        weight = beta**i
        data.add(*collect(world, teacher, student, weight, params.horizon))
        loss = train_on(student, optimizer, data, params.gradient_steps, params.batch_size, rng)
        row = {"iteration": i, "interactions": i * per_iteration, "wall_time_s": round(wall(), 1),
               "beta_i": weight, "loss": loss, "validation_success_rate": float("nan")}
        if i % params.validate_every == 0 or i == params.iterations:
            ev = evaluate_policy(student, validation_config, validation_forests,
                                 params.validation_episodes, seed=seed, progress=False)
            score = ev.metrics()["success_rate"]
            row["validation_success_rate"] = score
            # Ties go to the later student, trained on more aggregated data: of two tied 7 m/s
            # students the earlier scored 3 points lower on fresh forests (dagger_selection/).
            if score >= best_score:
                best_state, best_score, best_iteration = (
                    copy.deepcopy(student.net.state_dict()), score, i)
            curve.append(row)
            _save(checkpoint, fingerprint, i, student, optimizer, best_state, best_score,
                  best_iteration, curve, wall(), data, rng, world)
        else:
            curve.append(row)

    student.net.load_state_dict(best_state)
    record = {"stage": "dagger", "speed": config.speed, "beta": beta,
              "interactions": params.iterations * per_iteration,
              "wall_time_s": round(wall(), 1), "best_iteration": best_iteration,
              "best_validation_success_rate": best_score,
              "torch_threads": torch.get_num_threads()}
    student.meta = {**student.meta, "stage": "dagger", **record}
    return student, curve, record


def _save(path: Path, fingerprint: str, iteration: int, student: Policy, optimizer, best_net,
          best_score: float, best_iteration: int, curve: list[dict], wall: float,
          data: DaggerData, rng, world: SwarmWorld) -> None:
    with atomic_folder(path) as tmp:
        torch.save({"net": student.net.state_dict(), "optimizer": optimizer.state_dict(),
                    "best_net": best_net, "best_score": best_score,
                    "best_iteration": best_iteration, "iteration": iteration, "curve": curve,
                    "wall": wall, "size": data.size, "rng": rng.bit_generator.state,
                    "world_rng": world.rng.bit_generator.state}, tmp / "state.pt")
        np.save(tmp / "obs.npy", data.obs[:data.size])
        np.save(tmp / "labels.npy", data.labels[:data.size])
        (tmp / "fingerprint").write_text(fingerprint)


def _load(path: Path, fingerprint: str) -> dict | None:
    try:
        if (path / "fingerprint").read_text() != fingerprint:
            return None
        state = torch.load(path / "state.pt", weights_only=False)
    except OSError:
        return None
    state["obs"] = np.load(path / "obs.npy")
    state["labels"] = np.load(path / "labels.npy")
    return state
