"""Time per decision of main's teacher against the one-pass equivariant teacher, on this machine.

    PYTHONPATH=CLONE/src python reports/exploration/mirror/one_pass/cost.py 2 6 > cost.txt   (in CLONE)

Run in a clone with ``one_pass_teacher.patch`` applied. Builds teacher@5's PPO as ``teacher_run``
does (params.yaml), once with ``symmetric`` off (main's recipe) and once on, and times rollouts of
50 swarms x 5 drones x 100 decisions after a warm-up one, alternating the two so that a machine
that slows down slows both: ``collect_rollouts`` (policy forward + environment) and ``train``
(3 epochs of minibatches, forward and backward) separately.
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
from replicate.world.swarm import TeacherMirror

threads, rollouts = int(sys.argv[1]), int(sys.argv[2])
params = load_params("params.yaml")
set_threads(threads)
config, _ = _worlds(params, 5.0)
forests = Forests.load(paths.forests_file("train"))
models = {}
for symmetric in (False, True):
    run = dataclasses.replace(teacher_run(params), symmetric=symmetric)
    env = SwarmVecEnv(config, forests, run.n_envs, "teacher", seed=0,
                      restart_together_share=run.restart_together_share)
    model = make_ppo(run, env)
    if symmetric:
        model.policy.attach(TeacherMirror.of(config), model.get_env())
    model._setup_learn(run.total_timesteps)
    callback = CallbackList([])
    callback.init_callback(model)
    models[symmetric] = model, callback

times = {key: [0.0, 0.0] for key in models}
for rollout in range(rollouts + 1):
    for symmetric, (model, callback) in models.items():
        start = time.perf_counter()
        model.collect_rollouts(model.env, callback, model.rollout_buffer, model.n_steps)
        collected = time.perf_counter()
        model.train()
        if rollout > 0:  # the first one warms up torch and numba
            times[symmetric][0] += collected - start
            times[symmetric][1] += time.perf_counter() - collected
decisions = run.n_steps * run.n_envs * config.n_drones
for symmetric, (collect, update) in times.items():
    name = "one-pass equivariant" if symmetric else "main's recipe"
    per_million = (collect + update) / rollouts / decisions * 1e6
    print(f"{threads} thread(s), {name}: collect {collect / rollouts:.2f} s + update "
          f"{update / rollouts:.2f} s per rollout of {decisions:,} decisions = {per_million:.1f} s per 1 M")
