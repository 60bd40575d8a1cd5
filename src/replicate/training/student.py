"""The vision-based student's pre-training (Alg. 1 line 3): PPO until forward flight."""

from __future__ import annotations

from replicate.config import Params
from replicate.policies import Policy
from replicate.training.ppo import PPORun, train_ppo
from replicate.world.config import WorldConfig
from replicate.world.forest import Forests


def pretrain_run(params: Params, speed: float) -> PPORun:
    """PPO settings of the pre-training stage.

    Stopping test: a rollout whose mean v_x over all drones and steps reaches
    ``forward_fraction * v_ref``, or the interaction budget, whichever comes first.
    """
    s = params.student_pretrain
    return PPORun(
        name="student_pretrain", observation="student", total_timesteps=s.max_timesteps,
        n_envs=s.n_envs, n_steps=s.n_steps, batch_size=s.batch_size, n_epochs=s.n_epochs,
        learning_rate=s.learning_rate, net_arch=s.net_arch, value_arch=s.value_arch,
        checkpoint_every=s.checkpoint_every, seed=params.seed + 1,
        stop_mean_vx=s.forward_fraction * speed, log_std_init=s.log_std_init)


def pretrain_student(params: Params, config: WorldConfig, forests: Forests, checkpoint,
                     fingerprint: str) -> tuple[Policy, list[dict], dict]:
    """Pre-train the student for ``config.speed``."""
    return train_ppo(pretrain_run(params, config.speed), config, forests, checkpoint, fingerprint)
