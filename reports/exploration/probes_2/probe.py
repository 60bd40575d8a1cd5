"""Quick teacher probe: python probe.py NAME key=value ..."""
import sys, json, time, csv, os
from pathlib import Path
from replicate.cli import set_threads
set_threads(1)
from replicate.training.ppo import PPORun, train_ppo, _RolloutLog
from replicate.world.config import WorldConfig
from replicate.world.forest import generate_forests, Stream

name = sys.argv[1]
import os
if os.environ.get("POS"):
    import numpy as np
    import replicate.world.swarm as S, replicate.envs.vec_env as V
    S.TEACHER_OBS_DIM = V.TEACHER_OBS_DIM = 42
    orig_q = S.SwarmWorld.quad_observation
    def quad(self, envs=slice(None)):
        q = orig_q(self, envs)
        return np.concatenate([q, self.position[envs][..., 1:3]], axis=-1)
    S.SwarmWorld.quad_observation = quad
kw = dict(name="teacher", observation="teacher", total_timesteps=4_000_000, n_envs=50, n_steps=100,
          batch_size=6250, n_epochs=5, learning_rate=3e-4, net_arch=[512, 512], value_arch=[512, 512],
          checkpoint_every=4, seed=0, log_std_init=-1.5, curriculum_timesteps=2_000_000, curriculum_start=0.1,
          reward_clip=1000.0)
speed = 3.0
REPEAT = int(os.environ.get("REPEAT", "1"))
if REPEAT > 1:
    import numpy as np
    from replicate.envs.vec_env import SwarmVecEnv
    from replicate.world.swarm import Outcome
    def step_wait(self):
        world = self.world
        reward = np.zeros((world.n_envs, world.n_drones))
        done = np.zeros_like(reward, dtype=bool); trunc = np.zeros_like(done)
        outcome = np.zeros(reward.shape, dtype=np.int64)
        for _ in range(REPEAT):
            r = world.step(self._actions)
            reward += r.reward
            ended = (r.terminated | r.truncated) & ~done
            outcome[ended] = r.outcome[ended]; trunc |= r.truncated & ended
            done |= ended
            if not world.alive.any(): break
        obs = self._observe()
        infos = [{} for _ in range(self.num_envs)]
        flat_done = done.reshape(-1)
        if flat_done.any():
            oc = outcome.reshape(-1); tr = trunc.reshape(-1)
            for k in np.flatnonzero(flat_done):
                infos[k] = {"terminal_observation": obs[k].copy(), "TimeLimit.truncated": bool(tr[k]),
                            "outcome": Outcome(oc[k]).name}
            world.spawn(done)
            world.reset(world.steps >= self.config.max_steps)
            envs = np.flatnonzero(done.any(axis=1))
            obs.reshape(world.n_envs, world.n_drones, -1)[envs] = world.observation(self.kind, envs)
        return obs, reward.reshape(-1).astype(np.float32), flat_done, infos
    SwarmVecEnv.step_wait = step_wait
for a in sys.argv[2:]:
    k, v = a.split("=")
    if k == "speed": speed = float(v); continue
    kw[k] = type(kw[k])(eval(v)) if k in kw and not isinstance(kw[k], bool) else eval(v)
run = PPORun(**kw)
print(run)
cfg = WorldConfig(speed=speed)
forests = generate_forests(cfg, 100, 0, Stream.TRAIN)
out = Path(f"/tmp/probes/{name}")
out.mkdir(exist_ok=True)
orig = _RolloutLog._on_rollout_end
def hook(self):
    orig(self)
    r = self.curve[-1]
    with open(out / "curve.txt", "a") as f:
        f.write(" ".join(f"{k}={v:.3g}" if isinstance(v, float) else f"{k}={v}" for k, v in r.items()) + "\n")
_RolloutLog._on_rollout_end = hook
policy, curve, record = train_ppo(run, cfg, forests, out / "ckpt", name)
policy.save(out / "policy")
print(record)
