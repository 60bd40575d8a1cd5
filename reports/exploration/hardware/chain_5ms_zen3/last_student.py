"""The DAgger checkpoint's last student as a policy folder that `replicate evaluate --policy` takes.

The dagger stage ships the student with the best validation score; its checkpoint also holds the
student after the last iteration. This loads the shipped student (the normalisation is the same
for both), swaps in the last weights and notes their iteration in the meta.
Usage: python last_student.py CLONE OUT   (then: bash ../../evaluate_fresh.sh OUT 5 NAME)
"""
import sys
from pathlib import Path

import torch

from replicate.policies import load_policy

clone, out = Path(sys.argv[1]), Path(sys.argv[2])
state = torch.load(clone / ".checkpoints/dagger_5ms/state.pt", weights_only=False)
student = load_policy(clone / "data/models/student_5ms")
student.net.load_state_dict(state["net"])
student.meta = {**student.meta, "weights": f"iteration {state['iteration']} (last)"}
student.save(out)
print(f"iteration {state['iteration']}; the shipped one is {state['best_iteration']} "
      f"(validation {state['best_score']})")
