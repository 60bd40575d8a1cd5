"""DAgger's rollouts (Alg. 1 lines 6-8) and its choice of student."""

from types import SimpleNamespace

import numpy as np
import pytest
import torch

from replicate import SwarmWorld, WorldConfig, generate_forests, Stream
from replicate.config import DaggerParams
from replicate.policies import Normalization, Policy, build_mlp
from replicate.training import dagger
from replicate.training.dagger import collect


class Forward:
    """A stand-in policy that flies straight ahead and records each swarm's clock when asked."""

    def __init__(self, world: SwarmWorld):
        self.world, self.clocks = world, []

    def act(self, obs: np.ndarray) -> np.ndarray:
        self.clocks.append(self.world.steps.copy())
        action = np.zeros(obs.shape[:-1] + (3,), np.float32)
        action[..., 0] = 0.3
        return action


def test_rollouts_longer_than_the_time_limit_restart_the_swarm():
    config = WorldConfig(speed=7.0, length=20.0, obstacle_start=15.0, control_steps=5)
    world = SwarmWorld(config, generate_forests(config, 2, 0, Stream.TRAIN), 2, seed=0, respawn=True)
    teacher = Forward(world)
    limit = -(-config.max_steps // config.control_steps)  # decisions
    obs, labels = collect(world, teacher, Forward(world), 0.5, horizon=3 * limit)
    assert len(obs) == len(labels) == 3 * limit * 2 * config.n_drones
    # Every sample comes from a swarm inside its time limit, not from drones timing out at the line.
    assert max(clock.max() for clock in teacher.clocks) < config.max_steps


class ScriptedValidation:
    """Stands in for ``evaluate_policy``: returns the next scripted success rate and keeps a copy
    of the weights it was shown."""

    def __init__(self, scores):
        self.scores, self.weights = list(scores), []

    def __call__(self, policy, *args, **kwargs):
        self.weights.append({k: v.clone() for k, v in policy.net.state_dict().items()})
        score = self.scores[len(self.weights) - 1]
        return SimpleNamespace(metrics=lambda: {"success_rate": score})


def tiny_policy(kind: str, dim: int) -> Policy:
    torch.manual_seed(0)
    meta = {"kind": kind, "speed": 3.0, "obs_dim": dim, "net_arch": [8]}
    return Policy(build_mlp(dim, [8]), Normalization(np.zeros(dim), np.ones(dim)), meta)


@pytest.mark.parametrize("scores, kept", [
    ([0.5, 0.8, 0.6, 0.7], 2),       # a strict best
    ([0.5, 0.8, 0.6, 0.8, 0.7], 4),  # tied bests: the later one, trained on more data
])
def test_dagger_keeps_the_latest_of_the_best_validated_students(monkeypatch, tmp_path, scores,
                                                                kept):
    config = WorldConfig(speed=3.0, length=20.0, obstacle_start=15.0)
    forests = generate_forests(config, 2, 0, Stream.TRAIN)
    world = SwarmWorld(config, forests, 1, seed=0)
    teacher = tiny_policy("teacher", world.teacher_observation().shape[-1])
    student = tiny_policy("student", world.student_observation().shape[-1])
    validation = ScriptedValidation(scores)
    monkeypatch.setattr(dagger, "evaluate_policy", validation)
    params = DaggerParams(iterations=len(scores), horizon=5, gradient_steps=2, batch_size=8,
                          validate_every=1, validation_episodes=1)
    best, _, record = dagger.run_dagger(teacher, student, params, 0.99, config, forests, config,
                                        forests, seed=0, checkpoint=tmp_path / "ckpt",
                                        fingerprint="test")
    assert record["best_iteration"] == kept
    assert record["best_validation_success_rate"] == max(scores)
    for name, weight in best.net.state_dict().items():
        assert torch.equal(weight, validation.weights[kept - 1][name])
