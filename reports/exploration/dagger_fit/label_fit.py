"""How well a DAgger student fits its teacher's labels where the teacher steers hard.

    python reports/exploration/dagger_fit/label_fit.py data/models/student_7ms .checkpoints/dagger_7ms

Draws 50,000 samples (seed 0) from the dagger stage's aggregated dataset D (its resumable
checkpoint: student observations and teacher actions, Alg. 1) and compares the kept student's
actions with the teacher's labels on the sideways axis a_y, split by how hard the teacher steers.
A student that cannot tell from its camera which way the teacher would dodge (the teacher sees
cylinders out of view) regresses to the mean of left and right, Eq. 6 being an L2 loss.
"""

import sys
from pathlib import Path

import numpy as np

from replicate.cli import set_threads
from replicate.policies import load_policy

set_threads(1)
student, data = load_policy(sys.argv[1]), Path(sys.argv[2])
obs, labels = np.load(data / "obs.npy", mmap_mode="r"), np.load(data / "labels.npy")
idx = np.sort(np.random.default_rng(0).choice(len(labels), 50_000, replace=False))
teacher_y = labels[idx, 1]
student_y = np.concatenate([student.act(obs[chunk])[:, 1] for chunk in np.array_split(idx, 50)])

print(f"{sys.argv[1]} on {len(idx):,} of {len(labels):,} samples of {data}")
print("teacher |a_y|   share   student |a_y| (median)   same sign   mean squared error")
for low, high in [(0.0, 0.2), (0.2, 0.5), (0.5, 0.95), (0.95, 1.01)]:
    band = (np.abs(teacher_y) >= low) & (np.abs(teacher_y) < high)
    same = np.sign(student_y[band]) == np.sign(teacher_y[band])
    print(f"{low:4.2f}-{min(high, 1):4.2f}     {band.mean():6.1%}   {np.median(np.abs(student_y[band])):20.2f}"
          f"   {same.mean():9.1%}   {np.mean((student_y[band] - teacher_y[band]) ** 2):17.3f}")
