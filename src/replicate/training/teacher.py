"""The state-based teacher (Sec. II-B): PPO with Table I on privileged observations."""

from __future__ import annotations

from replicate.config import Params
from replicate.policies import Policy
from replicate.training.ppo import PPORun, train_ppo
from replicate.world.config import WorldConfig
from replicate.world.forest import Forests


def teacher_run(params: Params) -> PPORun:
    """The PPO settings of the teacher stage."""
    t = params.teacher
    # Table I's discount and GAE lambda are per dt; a decision holds its action control_steps x dt.
    gamma = t.gamma**params.control_steps
    gae_lambda = t.gae_lambda**params.control_steps
    return PPORun(
        name="teacher", observation="teacher", total_timesteps=t.total_timesteps,
        n_envs=t.n_envs, n_steps=t.n_steps, batch_size=t.batch_size, n_epochs=t.n_epochs,
        learning_rate=t.learning_rate, gamma=gamma, gae_lambda=gae_lambda,
        clip_range=t.clip_range, ent_coef=t.ent_coef, vf_coef=t.vf_coef, net_arch=t.net_arch,
        value_arch=t.net_arch, checkpoint_every=t.checkpoint_every, seed=params.seed,
        log_std_init=t.log_std_init, log_std_fixed=t.log_std_fixed,
        curriculum_timesteps=t.curriculum_timesteps, curriculum_start=t.curriculum_start,
        reward_clip=t.reward_clip,
        learning_rate_start=t.learning_rate_start,
        learning_rate_settle_timesteps=t.learning_rate_settle_timesteps,
        learning_rate_decay_timesteps=t.learning_rate_decay_timesteps,
        restart_together_share=t.restart_together_share)


def train_teacher(params: Params, config: WorldConfig, forests: Forests, checkpoint,
                  fingerprint: str) -> tuple[Policy, list[dict], dict]:
    """Train the teacher for ``config.speed``; see :func:`replicate.training.ppo.train_ppo`."""
    return train_ppo(teacher_run(params), config, forests, checkpoint, fingerprint)
