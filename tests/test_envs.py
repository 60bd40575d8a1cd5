"""The SB3 VecEnv, tested as SB3's tests/test_vec_envs.py tests its own, and the PettingZoo view."""

import numpy as np
import pytest
from pettingzoo.test import parallel_api_test
from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

import replicate
from replicate import SwarmVecEnv, WorldConfig, generate_forests, Stream


@pytest.fixture(params=["teacher", "student"])
def kind(request):
    return request.param


def make_env(kind, config=None, n_envs=3, seed=0):
    config = config or WorldConfig()
    return SwarmVecEnv(config, generate_forests(config, 4, 0, Stream.TRAIN), n_envs, kind, seed)


def test_spaces_and_shapes(kind):
    env = make_env(kind)
    obs = env.reset()
    assert env.num_envs == 15
    assert obs.shape == (15, 42 if kind == "teacher" else 216) and obs.dtype == np.float32
    assert env.observation_space.contains(obs[0])
    obs, reward, done, infos = env.step(np.stack([env.action_space.sample() for _ in range(15)]))
    assert obs.shape[0] == reward.shape[0] == done.shape[0] == len(infos) == 15
    assert reward.dtype == np.float32 and done.dtype == bool


def test_auto_reset_gives_terminal_observation(kind):
    env = make_env(kind)
    env.reset()
    # Full throttle up: every drone leaves the map through the ceiling.
    actions = np.tile([0.0, 0.0, 1.0], (15, 1))
    for _ in range(200):
        obs, reward, done, infos = env.step(actions)
        if done.any():
            break
    assert done.all()
    for k in range(15):
        info = infos[k]
        assert info["outcome"] == "OUT_OF_MAP" and info["TimeLimit.truncated"] is False
        assert info["terminal_observation"][5] > 0  # still climbing when it ended (v_z slot)
        assert reward[k] == -1000.0
    np.testing.assert_allclose(obs[:, 3:6], 0.0)  # respawned at rest
    np.testing.assert_allclose(env.world.position[..., 2], 5.0)


def test_truncation_only_at_the_time_limit():
    config = WorldConfig(time_limit_factor=0.05)
    env = make_env("teacher", config)
    env.reset()
    forest_before = env.world.centers.copy()
    for step in range(1, config.max_steps + 1):
        obs, reward, done, infos = env.step(np.zeros((15, 3)))
        if step < config.max_steps:
            assert not done.any()
    assert done.all() and all(info["TimeLimit.truncated"] for info in infos)
    assert (env.world.steps == 0).all()
    assert not np.array_equal(env.world.centers, forest_before)  # a new forest was drawn


def test_a_swarm_that_restarts_together_cuts_its_survivors_short():
    env = SwarmVecEnv(WorldConfig(), generate_forests(WorldConfig(), 4, 0, Stream.TRAIN), 2,
                      restart_together_share=0.5, seed=0)
    env.reset()
    # Drone 0 of each swarm climbs out through the ceiling; the others hover.
    actions = np.zeros((2, 5, 3))
    actions[:, 0, 2] = 1.0
    for _ in range(200):
        obs, reward, done, infos = env.step(actions.reshape(10, 3))
        if done.any():
            break
    # Swarm 0 restarts as a whole: its ender has an outcome, its survivors are truncated.
    assert done[:5].all()
    assert infos[0]["outcome"] == "OUT_OF_MAP" and infos[0]["TimeLimit.truncated"] is False
    for k in range(1, 5):
        assert infos[k]["TimeLimit.truncated"] is True and "outcome" not in infos[k]
        assert "terminal_observation" in infos[k]
    assert env.world.steps[0] == 0
    np.testing.assert_allclose(env.world.velocity[0], 0.0)
    # Swarm 1 keeps the one-by-one rule: only its ender respawns, its clock runs on.
    assert done[5] and not done[6:].any() and infos[5]["outcome"] == "OUT_OF_MAP"
    assert all(infos[k] == {} for k in range(6, 10))
    assert env.world.steps[1] > 0
    np.testing.assert_allclose(env.world.velocity[1, 0], 0.0)


@pytest.mark.parametrize("share", [-0.1, 1.1])
def test_restart_together_share_outside_0_1_is_refused(share):
    with pytest.raises(ValueError, match="restart_together_share must be in \\[0, 1\\]"):
        SwarmVecEnv(WorldConfig(), generate_forests(WorldConfig(), 1, 0, Stream.TRAIN), 2,
                    restart_together_share=share)


def test_seed_makes_resets_reproducible():
    a, b = make_env("teacher"), make_env("teacher")
    a.seed(7)
    b.seed(7)
    np.testing.assert_array_equal(a.reset(), b.reset())
    actions = np.random.default_rng(0).uniform(-1, 1, (30, 15, 3))
    for act in actions:
        np.testing.assert_array_equal(a.step(act)[0], b.step(act)[0])


def test_attribute_plumbing():
    env = make_env("teacher")
    assert env.get_attr("kind") == ["teacher"] * 15
    assert env.env_is_wrapped(VecNormalize) == [False] * 15
    assert len(env.env_method("seed", 3, indices=[0, 1])) == 2


def test_ppo_runs_on_the_env():
    env = VecNormalize(VecMonitor(make_env("teacher", n_envs=2)))
    model = PPO("MlpPolicy", env, n_steps=16, batch_size=80, n_epochs=1, seed=0,
                policy_kwargs={"net_arch": [16]})
    model.learn(64)
    assert model.num_timesteps >= 64


@pytest.mark.parametrize("observation", ["teacher", "student"])
def test_parallel_env_passes_pettingzoo_api_test(observation):
    parallel_api_test(replicate.parallel_env(speed=3, observation=observation), num_cycles=300)


def test_parallel_env_removes_finished_agents():
    env = replicate.parallel_env(speed=3)
    env.reset(seed=0)
    for _ in range(300):
        obs, rewards, terms, truncs, infos = env.step({a: np.array([0, 0, 1.0]) for a in env.agents})
        if not env.agents:
            break
    assert env.agents == [] and all(info["outcome"] == "OUT_OF_MAP" for info in infos.values())
