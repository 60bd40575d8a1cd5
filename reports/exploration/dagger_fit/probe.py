"""Probe: is the DAgger student under-fitted? Fit the final student longer on its own data set D.

    python reports/exploration/dagger_fit/probe.py 7 .checkpoints/dagger_7ms 3000
    python reports/exploration/dagger_fit/probe.py 7 .checkpoints/dagger_7ms 3000 0.998

The dagger@v stage gives the student 20 Adam steps of 512 samples per iteration (Alg. 1 line 10
with a bounded budget), about 8 passes over the final D in all, most of them over its early part.
This starts from the last iteration's weights and optimiser in the stage's checkpoint, keeps
training on all of D (the stage's learning rate and minibatch; 5 % of D held out for the loss),
and every 500 steps scores the student as the stage does (20 validation forests, the stage's
seed) and as evaluate@v does (100 evaluation forests). Prints one JSON line per score.
With a fourth argument d, the scores are those of an exponential moving average of the weights
(p_avg <- d p_avg + (1 - d) p after every step; 0.998 averages over ~500 steps).
"""

import copy
import json
import sys
from pathlib import Path

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).parents[1] / "probes_4"))
from common import score  # noqa: E402
from replicate import paths  # noqa: E402
from replicate.cli import _worlds, set_threads  # noqa: E402
from replicate.config import load_params  # noqa: E402
from replicate.evaluation.evaluate import evaluate_policy  # noqa: E402
from replicate.policies import load_policy  # noqa: E402
from replicate.world.forest import Forests  # noqa: E402

set_threads(1)
speed, checkpoint, steps = float(sys.argv[1]), Path(sys.argv[2]), int(sys.argv[3])
decay = float(sys.argv[4]) if len(sys.argv) > 4 else None
params = load_params("params.yaml")
_, eval_config = _worlds(params, speed)
validation = Forests.load(paths.forests_file("validation"))

state = torch.load(checkpoint / "state.pt", weights_only=False)
size = state["size"]
obs, labels = np.load(checkpoint / "obs.npy")[:size], np.load(checkpoint / "labels.npy")[:size]
student = load_policy(f"data/models/student_{speed:g}ms")  # same net and normalisation
student.net.load_state_dict(state["net"])
optimizer = torch.optim.Adam(student.net.parameters(), lr=params.dagger.learning_rate)
optimizer.load_state_dict(state["optimizer"])

rng = np.random.default_rng(params.seed)
held_out = rng.random(size) < 0.05
train_idx, test_idx = np.nonzero(~held_out)[0], np.nonzero(held_out)[0]
scored = copy.deepcopy(student) if decay is not None else student  # the weights scored
x_test = torch.as_tensor(student.normalization(obs[test_idx]))
y_test = torch.as_tensor(labels[test_idx])


def report(done: int, train_loss: float) -> None:
    with torch.no_grad():
        test_loss = ((scored.net(x_test) - y_test) ** 2).sum(dim=1).mean().item()
    val = evaluate_policy(scored, eval_config, validation, params.dagger.validation_episodes,
                          seed=params.seed, progress=False).metrics()["success_rate"]
    ev = score(params, scored, eval_config)
    print(json.dumps({"extra_steps": done, "train_loss": round(train_loss, 4),
                      "held_out_loss": round(test_loss, 4), "validation": val,
                      "evaluation": ev["success_rate"], "failures": ev["failures"],
                      "mean_vx": round(ev["mean_vx"], 2)}), flush=True)


student.net.eval()
report(0, float("nan"))
losses = []
for step in range(1, steps + 1):
    student.net.train()
    idx = train_idx[rng.integers(len(train_idx), size=params.dagger.batch_size)]
    x, y = torch.as_tensor(student.normalization(obs[idx])), torch.as_tensor(labels[idx])
    loss = ((student.net(x) - y) ** 2).sum(dim=1).mean()  # Eq. (6)
    optimizer.zero_grad()
    loss.backward()
    optimizer.step()
    losses.append(loss.item())
    if decay is not None:
        with torch.no_grad():
            for p_avg, p in zip(scored.net.parameters(), student.net.parameters()):
                p_avg.mul_(decay).add_(p, alpha=1 - decay)
    if step % 500 == 0:
        student.net.eval()
        report(step, float(np.mean(losses[-500:])))
