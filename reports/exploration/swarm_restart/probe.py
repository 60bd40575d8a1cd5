"""Probe: train the teacher in a world whose swarms restart together.

    python reports/exploration/swarm_restart/probe.py PARAMS SPEED BUDGET OUT [SHARE]

In the pipeline's training world (``SwarmWorld.restart``) a drone whose episode ends restarts
alone at the start line while its swarm flies on, so in training drones fly near each other
half as often as in evaluation (``../probes_4/neighbour_distance.py``). Here, as soon as one
drone of a swarm ends, the whole swarm gets a new forest and a new start; the drones still
flying are truncated (their value is bootstrapped, as at the time limit) and are not counted as
episodes in the learning curve. With SHARE < 1 only that share of the swarms restarts together. Everything else is the teacher stage of PARAMS, stopped at BUDGET
decisions. Writes curve.csv, record.json, policy/ and eval.json to OUT (resumable).

The recorded runs used a subclass of ``SwarmVecEnv`` with this rule; it is now the teacher's
``restart_together_share`` (``SwarmWorld.restart``), which gives the same observations, rewards,
dones and infos step for step (checked over 3,000 steps at share 0.5).
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parents[1] / "probes_4"))
from common import train_and_score  # noqa: E402
from replicate.cli import set_threads  # noqa: E402
from replicate.config import load_params  # noqa: E402
from replicate.training.teacher import teacher_run  # noqa: E402


def main() -> None:
    params_file, speed, budget, out = sys.argv[1], float(sys.argv[2]), int(sys.argv[3]), Path(sys.argv[4])
    share = float(sys.argv[5]) if len(sys.argv) > 5 else 1.0
    params = load_params(params_file)
    set_threads(params.threads)
    run = teacher_run(params)
    run.total_timesteps = budget
    run.restart_together_share = share
    train_and_score(params, run, speed, out, f"swarm-restart-together-{share}-{params_file}-{budget}")


if __name__ == "__main__":
    main()
