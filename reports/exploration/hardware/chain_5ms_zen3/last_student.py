"""The DAgger checkpoint's last student as a policy folder that `replicate evaluate --policy` takes.

The dagger stage ships the student with the best validation score; its checkpoint also holds the
student after the last iteration. This copies the shipped folder (normalisation and meta are the
same for both) and swaps in the last weights.
Usage: python last_student.py CLONE OUT   (then: bash ../../evaluate_fresh.sh OUT 5 NAME)
"""
import shutil
import sys
from pathlib import Path

import torch

clone, out = Path(sys.argv[1]), Path(sys.argv[2])
state = torch.load(clone / ".checkpoints/dagger_5ms/state.pt", weights_only=False)
shutil.copytree(clone / "data/models/student_5ms", out)
torch.save(state["net"], out / "policy.pt")
print(f"iteration {state['iteration']}; the shipped one is {state['best_iteration']} "
      f"(validation {state['best_score']})")
