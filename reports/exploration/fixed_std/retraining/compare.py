"""The 100 M fixed-noise teachers and their students against the shipped policies over 300 forests
(evaluation forests, seeds 1001 and 1002): conditions 1 and 2 of the adoption rule in ../README.md,
the teachers' log_std (it should still be -1.5 on every axis) and training success per 4 M
decisions. Condition 3 is ../../activation/teacher_actions.py's output (teacher_actions.txt).

    python reports/exploration/fixed_std/retraining/compare.py     # from the repository root
"""

import runpy
from pathlib import Path

HERE = Path(__file__).parent
# Loaded by path: both folders above hold a compare.py, so an import by name would find the wrong one.
entropy = runpy.run_path(str(HERE.parents[1] / "entropy" / "retraining" / "compare.py"), run_name="entropy")
entropy["report"](HERE, "log_std fixed")  # the entropy bonus's rule is this one's first two conditions
