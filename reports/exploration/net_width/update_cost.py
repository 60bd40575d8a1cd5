"""Where a teacher rollout's wall time goes: collecting it in the swarm VecEnv, or PPO's update.

    python reports/exploration/net_width/update_cost.py 2 512,512
    python reports/exploration/net_width/update_cost.py 2 256,256
    python reports/exploration/net_width/update_cost.py 2 256,256 128,128 6   # ../value_width/

Builds teacher@7's PPO as ``teacher_run`` does (params.yaml), with the policy and value MLPs set
to the width given (the value MLP to the third argument's, if given), and times three rollouts (or
the fourth argument's count) of 50 swarms x 5 drones x 100 decisions after a
warm-up one: ``collect_rollouts`` (policy forward + environment) and ``train`` (n_epochs passes of
minibatches, forward and backward) separately. The untrained policy flies into cylinders and
respawns often, so collection is if anything slower here than in a run that has learned to fly.
"""

import dataclasses
import sys
import time

from stable_baselines3.common.callbacks import CallbackList

from replicate import paths
from replicate.cli import _worlds, set_threads
from replicate.config import load_params
from replicate.envs.vec_env import SwarmVecEnv
from replicate.training.ppo import make_ppo
from replicate.training.teacher import teacher_run
from replicate.world.forest import Forests

threads, width = int(sys.argv[1]), [int(n) for n in sys.argv[2].split(",")]
value_width = [int(n) for n in sys.argv[3].split(",")] if len(sys.argv) > 3 else width
rollouts = int(sys.argv[4]) if len(sys.argv) > 4 else 3
params = load_params("params.yaml")
set_threads(threads)
run = dataclasses.replace(teacher_run(params), net_arch=width, value_arch=value_width)
config, _ = _worlds(params, 7.0)
env = SwarmVecEnv(config, Forests.load(paths.forests_file("train")), run.n_envs, "teacher", seed=0)
model = make_ppo(run, env)
model._setup_learn(run.total_timesteps)
callback = CallbackList([])
callback.init_callback(model)

collect = update = 0.0
for rollout in range(rollouts + 1):
    start = time.perf_counter()
    model.collect_rollouts(model.env, callback, model.rollout_buffer, model.n_steps)
    collected = time.perf_counter()
    model.train()
    if rollout > 0:  # the first one warms up torch and numba
        collect += collected - start
        update += time.perf_counter() - collected
decisions = rollouts * run.n_steps * env.num_envs
print(f"{threads} thread(s), MLP {width}, value MLP {value_width}: collect {collect / rollouts:.2f} s"
      f" + update {update / rollouts:.2f} s per rollout of {decisions // rollouts:,} decisions"
      f" = {decisions / (collect + update):,.0f} decisions/s")
