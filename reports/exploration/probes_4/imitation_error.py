"""How well a student imitates its teacher near its neighbours, over the evaluate stage's episodes.

    python reports/exploration/probes_4/imitation_error.py data/models/student_5ms data/models/teacher_5ms [DAGGER_CHECKPOINT]

Re-flies the student's evaluation episodes (same forests and seed) and asks the teacher, at every
decision of every flying drone, what it would have commanded there (Alg. 1's label). Decisions are
binned by the distance to the nearest flying neighbour; for each bin: its share of decisions, the
squared imitation error ||a_student - a_teacher||^2 (Eq. 6's summand), and each policy's command
along the horizontal direction away from that neighbour (positive: moving apart). A student that
fits its teacher everywhere but near neighbours errs there; one that pushes away less than its
teacher asks closes on its neighbours.

With DAGGER_CHECKPOINT (a dagger stage's `.checkpoints/dagger_<v>ms`), the same error is reported
on the aggregated dataset D the student was fitted on, so that a poor fit on D (too little
training) can be told from states D does not hold (the student visits states its data lacks).
"""

import sys
from pathlib import Path

import numpy as np

from common import nearest_neighbour, refly_evaluation
from replicate.policies import load_policy

BINS = [0.0, 1.0, 1.5, 2.0, 3.0, np.inf]


def summarise(name: str, distance: np.ndarray, student: np.ndarray, teacher: np.ndarray,
              away: np.ndarray) -> None:
    """Print one line per distance bin."""
    print(f"## {name} ({len(distance):,} decisions)")
    print("nearest neighbour | share | ||a_s - a_t||^2 | a_t away | a_s away")
    error = ((student - teacher) ** 2).sum(axis=1)
    for lo, hi in zip(BINS[:-1], BINS[1:]):
        m = (distance >= lo) & (distance < hi)
        if not m.any():
            continue
        print(f"{lo:g}-{hi:g} m | {m.mean():.1%} | {error[m].mean():.4f}"
              f" | {np.mean((teacher[m, :2] * away[m]).sum(1)):+.3f}"
              f" | {np.mean((student[m, :2] * away[m]).sum(1)):+.3f}")
    print(f"all | 100% | {error.mean():.4f}")


params, student, config, world = refly_evaluation(sys.argv[1])
teacher = load_policy(sys.argv[2])
rows = {"distance": [], "away": [], "student": [], "teacher": []}
while world.alive.any():
    alive = world.alive.copy()
    distance, away = nearest_neighbour(world.position, alive)
    a_s = student.act(world.observation("student"))
    a_t = teacher.act(world.observation("teacher"))
    for key, value in (("distance", distance), ("away", away), ("student", a_s), ("teacher", a_t)):
        rows[key].append(value[alive])
    world.step(a_s)
flown = {k: np.concatenate(v) for k, v in rows.items()}
summarise("the student's evaluation episodes", flown["distance"], flown["student"],
          flown["teacher"], flown["away"])

if len(sys.argv) > 3:
    checkpoint = Path(sys.argv[3])
    obs = np.load(checkpoint / "obs.npy", mmap_mode="r")
    labels = np.load(checkpoint / "labels.npy")
    swarm = config.quad_obs_dim  # o_swarm follows o_quad, nearest neighbour first
    distance = np.linalg.norm(obs[:, swarm:swarm + 3], axis=1)
    fitted = np.concatenate([student.act(np.asarray(obs[i:i + 50_000]))
                             for i in range(0, len(obs), 50_000)])
    # o_swarm points from this drone to the neighbour, so "away" is minus it.
    away = -np.asarray(obs[:, swarm:swarm + 2])
    away /= np.maximum(np.linalg.norm(away, axis=1, keepdims=True), 1e-9)
    summarise("the aggregated dataset D (its labels are the teacher's)", distance, fitted,
              labels, away)
