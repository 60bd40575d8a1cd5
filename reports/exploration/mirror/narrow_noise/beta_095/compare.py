"""The two students of DAgger with beta = 0.95 (seeds 0 and 1) against the bar of the rule in
README.md, each beside the beta = 0.99 student of the same teacher, over the same 300 forests:
``../mirror_dagger/compare.py``'s printout for this folder.

    python reports/exploration/mirror/narrow_noise/beta_095/compare.py     # from the repository root
"""

import runpy
from pathlib import Path

HERE = Path(__file__).parent
# Loaded by path: several exploration folders hold a compare.py.
mirror_dagger = runpy.run_path(str(HERE.parent / "mirror_dagger" / "compare.py"), run_name="mirror_dagger")

if __name__ == "__main__":
    mirror_dagger["main"](HERE, "beta 0.95", "beta 0.99")
