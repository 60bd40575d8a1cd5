"""Probe: train the teacher in a world whose swarms restart together.

    python reports/exploration/swarm_restart/probe.py PARAMS SPEED BUDGET OUT [SHARE]

In the pipeline's training world (``SwarmWorld.restart``) a drone whose episode ends restarts
alone at the start line while its swarm flies on, so in training drones fly near each other
half as often as in evaluation (``../probes_4/neighbour_distance.py``). Here, as soon as one
drone of a swarm ends, the whole swarm gets a new forest and a new start; the drones still
flying are truncated (their value is bootstrapped, as at the time limit) and are not counted as
episodes in the learning curve. With SHARE < 1 only that share of the swarms restarts together. Everything else is the teacher stage of PARAMS, stopped at BUDGET
decisions. Writes curve.csv, record.json, policy/ and eval.json to OUT (resumable).
"""

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parents[1] / "probes_4"))
from common import train_and_score  # noqa: E402
import replicate.training.ppo as ppo  # noqa: E402
from replicate.cli import set_threads  # noqa: E402
from replicate.config import load_params  # noqa: E402
from replicate.envs.vec_env import SwarmVecEnv  # noqa: E402
from replicate.training.teacher import teacher_run  # noqa: E402
from replicate.world.swarm import Outcome  # noqa: E402


class TogetherVecEnv(SwarmVecEnv):
    """The teacher's VecEnv, where the first ``share`` of the swarms restart as a whole once any
    of their drones ends; the others keep the pipeline's rule (``SwarmWorld.restart``)."""

    share = 1.0

    def step_wait(self):
        world = self.world
        together = np.arange(world.n_envs) < round(self.share * world.n_envs)
        result = world.step(self._actions)
        ended = result.terminated | result.truncated
        swarms = ended.any(axis=1) & together
        cut = swarms[:, None] & ~ended
        done = (ended | cut).reshape(-1)
        truncated = (result.truncated | cut).reshape(-1)
        obs = self._observe()
        infos = [{} for _ in range(self.num_envs)]
        outcome = result.outcome.reshape(-1)
        for k in np.flatnonzero(done):
            infos[k] = {"terminal_observation": obs[k].copy(), "TimeLimit.truncated": bool(truncated[k])}
            if ended.reshape(-1)[k]:
                infos[k]["outcome"] = Outcome(outcome[k]).name
        world.reset(swarms)
        world.restart(ended & ~together[:, None])
        envs = np.flatnonzero(done.reshape(world.n_envs, -1).any(axis=1))
        if len(envs):
            obs.reshape(world.n_envs, world.n_drones, -1)[envs] = world.observation(self.kind, envs)
        return obs, result.reward.reshape(-1).astype(np.float32), done, infos


def main() -> None:
    params_file, speed, budget, out = sys.argv[1], float(sys.argv[2]), int(sys.argv[3]), Path(sys.argv[4])
    TogetherVecEnv.share = float(sys.argv[5]) if len(sys.argv) > 5 else 1.0
    params = load_params(params_file)
    set_threads(params.threads)
    ppo.SwarmVecEnv = TogetherVecEnv  # train_ppo builds its env from this name
    run = teacher_run(params)
    run.total_timesteps = budget
    train_and_score(params, run, speed, out, f"swarm-restart-together-{TogetherVecEnv.share}-{params_file}-{budget}")


if __name__ == "__main__":
    main()
