"""Bad input is refused before any compute, with the parameter and its range in the message."""

import numpy as np
import pytest
import torch

import replicate
from replicate import SwarmWorld, WorldConfig, generate_forests, Stream


@pytest.mark.parametrize("kwargs, match", [
    ({"speed": -3.0}, r"speed must be in \(0"),
    ({"speed": float("nan")}, "speed"),
    ({"radius_range": (1.0, 0.4)}, r"radius_range\[1\] must be in \[1"),
    ({"density": 0.0}, r"density must be in \(0"),
    ({"length": -1.0}, "length"),
    ({"start_z": 12.0}, "start_z"),
])
def test_bad_world_parameters(kwargs, match):
    with pytest.raises(ValueError, match=match):
        WorldConfig(**kwargs)


def test_image_size_not_divisible_by_pool():
    with pytest.raises(ValueError, match="camera.pool"):
        replicate.CameraConfig(width=165)


def test_unknown_observation_kind():
    with pytest.raises(ValueError, match="observation must be one of"):
        replicate.parallel_env(observation="lidar")


def test_nan_action(config):
    world = SwarmWorld(config, generate_forests(config, 1, 0, Stream.TRAIN), 1)
    action = np.zeros((1, 5, 3))
    action[0, 2, 1] = np.nan
    with pytest.raises(ValueError, match="action must be finite"):
        world.step(action)


def test_forests_for_another_map(config):
    forests = generate_forests(WorldConfig(length=45.0), 1, 0, Stream.EVALUATION)
    with pytest.raises(ValueError, match="length"):
        SwarmWorld(config, forests, 1)


def test_threads_hold_for_torch_after_a_numba_kernel():
    import torch
    from replicate.cli import set_threads

    set_threads(1)
    replicate.depth_features(np.array([[0, 0, 5.0]]), [0.0], np.array([[5.0, 0.0]]), [1.0])
    assert torch.get_num_threads() == 1


def test_a_policy_refuses_a_world_it_was_not_trained_for():
    import torch.nn as nn

    from replicate.policies import Normalization, Policy
    from replicate.world.config import WorldConfig

    policy = Policy(nn.Sequential(nn.Linear(42, 3)), Normalization(np.zeros(42), np.ones(42)),
                    {"kind": "teacher", "speed": 3.0, "control_steps": 5,
                     "observe_position": True})
    policy.check_world(WorldConfig(control_steps=5))
    with pytest.raises(ValueError, match="control_steps=5"):
        policy.check_world(WorldConfig(control_steps=1))


@pytest.mark.parametrize("control_steps", [1, 5])
def test_teacher_discount_and_curriculum_follow_the_params(tmp_path, control_steps):
    import yaml

    from replicate.config import load_params
    from replicate.training.teacher import teacher_run

    params = {"control_steps": control_steps,
              "teacher": {"gamma": 0.99, "gae_lambda": 0.95, "total_timesteps": 40,
                          "curriculum_timesteps": 10}}
    (tmp_path / "params.yaml").write_text(yaml.safe_dump(params))
    run = teacher_run(load_params(tmp_path / "params.yaml"))
    # Table I's discount and lambda are per dt: a decision held control_steps x dt keeps them.
    assert run.gamma == pytest.approx(0.99**control_steps)
    assert run.gae_lambda == pytest.approx(0.95**control_steps)
    assert run.curriculum_timesteps == 10


@pytest.mark.parametrize("curriculum_timesteps, decisions, fraction", [
    (0, 0, 1.0),          # no curriculum: full forests from the start
    (100, 0, 0.1),        # starts at curriculum_start
    (100, 50, 0.55),      # linear ramp
    (100, 100, 1.0),      # full density once the curriculum is over...
    (100, 400, 1.0),      # ...and after it
])
def test_teacher_curriculum_ramps_the_density(tmp_path, curriculum_timesteps, decisions, fraction):
    from tqdm import tqdm

    from replicate.training.ppo import PPORun, _RolloutLog

    run = PPORun(name="teacher", observation="teacher", total_timesteps=400, n_envs=1, n_steps=1,
                 batch_size=1, n_epochs=1, learning_rate=1e-3, net_arch=[8], value_arch=[8],
                 checkpoint_every=1, seed=0, curriculum_timesteps=curriculum_timesteps,
                 curriculum_start=0.1)
    log = _RolloutLog(run, tmp_path, "f", [], 0.0, tqdm(disable=True))
    log.num_timesteps = decisions
    assert log.density_fraction() == pytest.approx(fraction)


@pytest.mark.parametrize("settle, decay, interactions, rate", [
    (100, 0, 0, 1e-3),            # starts at learning_rate_start
    (100, 0, 50, 6.5e-4),         # falls linearly...
    (100, 0, 100, 3e-4),          # ...to learning_rate at learning_rate_settle_timesteps
    (100, 0, 400, 3e-4),          # and holds it to the end of the run
    (100, 200, 200, 3e-4),        # with a decay over the last 200, held until they start...
    (100, 200, 300, 1.5e-4),      # ...then falls linearly...
    (100, 200, 400, 0.0),         # ...to 0 at the end of the run
    (0, 100, 0, 3e-4),            # a decay alone starts from learning_rate, not _start...
    (0, 100, 300, 3e-4),
    (0, 100, 350, 1.5e-4),        # ...and falls over the last 100
])
def test_teacher_learning_rate_schedule(tmp_path, settle, decay, interactions, rate):
    import yaml

    from replicate.config import load_params
    from replicate.training.ppo import learning_rate
    from replicate.training.teacher import teacher_run

    params = {"teacher": {"total_timesteps": 400, "learning_rate": 3e-4,
                          "learning_rate_start": 1e-3, "learning_rate_settle_timesteps": settle,
                          "learning_rate_decay_timesteps": decay}}
    (tmp_path / "params.yaml").write_text(yaml.safe_dump(params))
    schedule = learning_rate(teacher_run(load_params(tmp_path / "params.yaml")))
    # SB3 calls a schedule with progress_remaining = 1 - interactions / total_timesteps.
    assert schedule(1 - interactions / 400) == pytest.approx(rate)


def test_a_constant_learning_rate_reaches_sb3_as_a_number(tmp_path):
    import yaml

    from replicate.config import load_params
    from replicate.training.ppo import learning_rate
    from replicate.training.student import pretrain_run
    from replicate.training.teacher import teacher_run

    (tmp_path / "params.yaml").write_text(yaml.safe_dump(
        {"teacher": {"learning_rate": 2e-4, "learning_rate_settle_timesteps": 0}}))
    params = load_params(tmp_path / "params.yaml")
    assert learning_rate(teacher_run(params)) == 2e-4
    assert learning_rate(pretrain_run(params, 3.0)) == params.student_pretrain.learning_rate


def test_a_resumed_run_keeps_its_learning_rate_schedule(tmp_path):
    import gymnasium as gym
    from stable_baselines3 import PPO

    from replicate.training.ppo import StepSizeSchedule

    model = PPO("MlpPolicy", gym.make("Pendulum-v1"), n_steps=64, batch_size=64,
                learning_rate=StepSizeSchedule(1e-3, 3e-4, settle=100, decay=0, total=400), device="cpu")
    model.save(tmp_path / "model.zip")
    resumed = PPO.load(tmp_path / "model.zip", device="cpu")
    assert resumed.lr_schedule(1.0) == pytest.approx(1e-3)
    assert resumed.lr_schedule(0.875) == pytest.approx(6.5e-4)
    assert resumed.lr_schedule(0.5) == pytest.approx(3e-4)


@pytest.mark.parametrize("fixed", [True, False])
def test_log_std_fixed_holds_the_noise_through_training_and_a_resume(tmp_path, config, forests, fixed):
    from stable_baselines3 import PPO

    from replicate.training.ppo import PPORun, train_ppo

    def trained(total: int):
        run = PPORun(name="teacher", observation="teacher", total_timesteps=total, n_envs=1,
                     n_steps=8, batch_size=20, n_epochs=2, learning_rate=1e-2, net_arch=[8],
                     value_arch=[8], checkpoint_every=1, seed=0, log_std_init=-1.5,
                     log_std_fixed=fixed)
        train_ppo(run, config, forests, tmp_path, "f")
        return PPO.load(tmp_path / "model.zip", device="cpu").policy

    first = trained(40)
    actor_before = first.action_net.weight.detach().clone()
    resumed = trained(80)  # the same fingerprint and a raised budget: continued from the checkpoint
    assert not torch.equal(resumed.action_net.weight, actor_before)
    for policy in (first, resumed):
        held = torch.allclose(policy.log_std, torch.full((3,), -1.5))
        assert held == fixed
