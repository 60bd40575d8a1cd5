"""Speed, measured with pytest-benchmark and reported in the README, never asserted.

Run: ``pytest tests/test_benchmarks.py --benchmark-enable``
"""

import tracemalloc

import numba
import numpy as np
import pytest
import torch

from replicate import SwarmVecEnv, WorldConfig, depth_features, generate_forests, minpool_depth, render_depth, Stream

THREADS = [1, 2] if numba.config.NUMBA_NUM_THREADS >= 2 else [1]


@pytest.fixture(scope="module")
def scene():
    config = WorldConfig()
    forests = generate_forests(config, 1, 0, Stream.TRAIN)
    rng = np.random.default_rng(0)
    positions = np.column_stack([rng.uniform(0, 80, 250), rng.uniform(-10, 10, 250),
                                 rng.uniform(1, 11, 250)])
    yaws = rng.uniform(-np.pi, np.pi, 250)
    return positions, yaws, forests.centers[0], forests.radii[0]


@pytest.fixture(params=THREADS, ids=lambda n: f"{n}thread")
def threads(request):
    previous = numba.get_num_threads()
    numba.set_num_threads(request.param)
    yield request.param
    numba.set_num_threads(previous)


def test_bench_depth_features_250_cameras(benchmark, scene, threads):
    out = benchmark(depth_features, *scene)
    assert out.shape == (250, 12, 16)


def test_bench_render_and_pool_250_images(benchmark, scene):
    positions, yaws, centers, radii = scene

    def render_all():
        return [minpool_depth(render_depth(p, y, centers, radii)) for p, y in zip(positions, yaws)]

    out = benchmark.pedantic(render_all, rounds=3, iterations=1)
    assert len(out) == 250


@pytest.mark.parametrize("regime", ["drifting", "hovering"])
@pytest.mark.parametrize("kind", ["teacher", "student"])
def test_bench_vec_env_step_50_forests(benchmark, kind, regime, threads):
    """'drifting': fixed random accelerations, so drones crash and respawn every few steps;
    'hovering': zero actions, no respawns."""
    config = WorldConfig()
    env = SwarmVecEnv(config, generate_forests(config, 100, 0, Stream.TRAIN), 50, kind, seed=0)
    env.reset()
    scale = 0.3 if regime == "drifting" else 0.0
    actions = np.random.default_rng(0).uniform(-scale, scale, (env.num_envs, 3)).astype(np.float32)
    benchmark(env.step, actions)
    benchmark.extra_info["drones"] = env.num_envs


@pytest.fixture(params=THREADS, ids=lambda n: f"{n}torch")
def torch_threads(request):
    previous = torch.get_num_threads()
    torch.set_num_threads(request.param)
    yield request.param
    torch.set_num_threads(previous)


@pytest.mark.parametrize("width", [512, 256], ids=lambda w: f"mlp{w}x{w}")
def test_bench_teacher_ppo_minibatch(benchmark, width, torch_threads):
    """One of PPO's Adam steps on a 6,250-sample minibatch of teacher observations (42 values):
    the policy and value MLPs forward and backward, as PPO.train runs 20 of them a rollout."""
    from gymnasium import spaces
    from stable_baselines3.common.policies import ActorCriticPolicy

    obs_space = spaces.Box(-np.inf, np.inf, (42,), np.float32)
    policy = ActorCriticPolicy(obs_space, spaces.Box(-1, 1, (3,), np.float32), lambda _: 3e-4,
                               net_arch={"pi": [width, width], "vf": [width, width]})
    rng = np.random.default_rng(0)
    obs = torch.as_tensor(rng.normal(size=(6250, 42)), dtype=torch.float32)
    actions = torch.as_tensor(rng.uniform(-1, 1, (6250, 3)), dtype=torch.float32)

    def adam_step():
        values, log_prob, _ = policy.evaluate_actions(obs, actions)
        loss = values.square().mean() - log_prob.mean()
        policy.optimizer.zero_grad()
        loss.backward()
        policy.optimizer.step()
        return loss.item()

    first = adam_step()
    benchmark(adam_step)
    assert adam_step() < first  # the steps descend: the benchmark timed real updates


def test_250_drone_env_memory():
    config = WorldConfig()
    forests = generate_forests(config, 100, 0, Stream.TRAIN)
    tracemalloc.start()
    env = SwarmVecEnv(config, forests, 50, "student", seed=0)
    env.reset()
    for _ in range(100):
        env.step(np.zeros((env.num_envs, 3), np.float32))
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert peak < 200e6
