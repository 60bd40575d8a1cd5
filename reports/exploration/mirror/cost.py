"""Time per decision of teacher@5's PPO under two or more variants of the recipe, on this machine.

    PYTHONPATH=CLONE/src python reports/exploration/mirror/cost.py THREADS ROLLOUTS \
        NAME "FIELD=VALUE ..." [NAME "FIELD=VALUE ..." ...] > cost.txt             (in CLONE)

For example, in a clone with ``one_pass/one_pass_teacher.patch`` applied:

    ... cost.py 2 8 "main's recipe" "symmetric=false" "one-pass equivariant" "symmetric=true"

Builds teacher@5's PPO as ``teacher_run`` does (the clone's params.yaml), once per variant with
its ``PPORun`` fields replaced (values read as YAML), and times rollouts of 50 swarms x 5 drones
x 100 decisions after a warm-up one, alternating the variants so that a machine that slows down
slows all of them: ``collect_rollouts`` (policy forward + environment) and ``train`` (3 epochs
of minibatches, forward and backward) separately.
"""

import dataclasses
import sys
import time

import yaml
from stable_baselines3.common.callbacks import CallbackList

from replicate import paths
from replicate.cli import _worlds, set_threads
from replicate.config import load_params
from replicate.envs.vec_env import SwarmVecEnv
from replicate.training.ppo import make_ppo
from replicate.training.teacher import teacher_run
from replicate.world.forest import Forests
from replicate.world.swarm import TeacherMirror


def overrides(fields: str) -> dict:
    """``"symmetric=true net_arch=[256,256]"`` -> ``{"symmetric": True, "net_arch": [256, 256]}``"""
    return {key: yaml.safe_load(value) for key, value in (f.split("=", 1) for f in fields.split())}


threads, rollouts = int(sys.argv[1]), int(sys.argv[2])
variants = {name: overrides(fields) for name, fields in zip(sys.argv[3::2], sys.argv[4::2])}
params = load_params("params.yaml")
set_threads(threads)
config, _ = _worlds(params, 5.0)
forests = Forests.load(paths.forests_file("train"))
models = {}
for name, fields in variants.items():
    run = dataclasses.replace(teacher_run(params), **fields)
    env = SwarmVecEnv(config, forests, run.n_envs, "teacher", seed=0,
                      restart_together_share=run.restart_together_share)
    model = make_ppo(run, env)
    if run.symmetric:
        model.policy.attach(TeacherMirror.of(config), model.get_env())
    model._setup_learn(run.total_timesteps)
    callback = CallbackList([])
    callback.init_callback(model)
    models[name] = model, callback, run.n_steps * run.n_envs * config.n_drones

times = {name: [0.0, 0.0] for name in models}
for rollout in range(rollouts + 1):
    for name, (model, callback, _) in models.items():
        start = time.perf_counter()
        model.collect_rollouts(model.env, callback, model.rollout_buffer, model.n_steps)
        collected = time.perf_counter()
        model.train()
        if rollout > 0:  # the first one warms up torch and numba
            times[name][0] += collected - start
            times[name][1] += time.perf_counter() - collected
for name, (collect, update) in times.items():
    decisions = models[name][2]  # per variant: a variant may change n_steps or n_envs
    per_million = (collect + update) / rollouts / decisions * 1e6
    print(f"{threads} thread(s), {name}: collect {collect / rollouts:.2f} s + update "
          f"{update / rollouts:.2f} s per rollout of {decisions:,} decisions = {per_million:.1f} s per 1 M")
