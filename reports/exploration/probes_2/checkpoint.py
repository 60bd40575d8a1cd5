"""The set-up diag2.py and diag_exits.py share: a PPO checkpoint on 20 swarms of training forests."""
from replicate.cli import set_threads
set_threads(1)
from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import VecNormalize, VecMonitor
from replicate.envs.vec_env import SwarmVecEnv
from replicate.world.config import WorldConfig
from replicate.world.forest import generate_forests, Stream


def load(ck, frac, control_steps):
    """(venv, model, world) for the checkpoint folder ``ck`` at ``frac`` of the cylinders."""
    cfg = WorldConfig(speed=3.0, control_steps=control_steps)
    forests = generate_forests(cfg, 100, 0, Stream.TRAIN)
    env = SwarmVecEnv(cfg, forests, 20, "teacher", seed=5)
    env.world.density_fraction = frac
    venv = VecNormalize.load(ck + "/vecnormalize.pkl", VecMonitor(env)); venv.training = False
    model = PPO.load(ck + "/model.zip", env=venv, device="cpu")
    return venv, model, env.world
