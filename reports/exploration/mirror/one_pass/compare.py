"""The 5 m/s one-pass mirror-equivariant teacher (100 M decisions), and its student, over 300
forests (evaluation forests, seeds 1001 and 1002): conditions 1, 2, 4 and 5 of the rule in
README.md, against main's recipe's three 5 m/s draws (the shipped teacher,
../../hardware/chain_5ms_fixed_seed1/, ../../hardware/chain_5ms_session46/), and training success
per 4 M decisions against the shipped teacher's. Condition 3 is ``../../activation/teacher_actions.py``'s
output (teacher_actions.txt); condition 4 reads ``../cost.py``'s output after training (cost_after.txt).

    python reports/exploration/mirror/one_pass/compare.py     # from the repository root
"""

import re
import runpy
from pathlib import Path

HERE = Path(__file__).parent
# Loaded by path: several exploration folders hold a compare.py.
scratch = runpy.run_path(str(HERE.parent.parent / "noise_scratch" / "compare.py"), run_name="scratch")
MAX_COST_RATIO = 1.22  # condition 4: keeps main's 1.72 h chain on a Zen 3 within 2 h


def cost_ratio(path: Path, name: str) -> float:
    """Seconds per 1 M decisions of the variant ``name`` over main's, from ../cost.py's printout."""
    seconds = dict(re.findall(r"thread\(s\), (.+?): .* = ([\d.]+) s per 1 M", path.read_text()))
    return float(seconds[name]) / float(seconds["main's recipe"])


def condition_4(here: Path = HERE, name: str = "one-pass equivariant") -> None:
    """Print condition 4 for each of ``here``'s cost_before.txt and cost_after.txt that exists."""
    for file in ("cost_before.txt", "cost_after.txt"):
        if (here / file).exists():
            ratio = cost_ratio(here / file, name)
            print(f"condition 4 ({file}): {ratio:.3f} times main's time per decision; at most "
                  f"{MAX_COST_RATIO} asked: {'met' if ratio <= MAX_COST_RATIO else 'NOT met'}")


def main() -> None:
    scratch["report"](HERE, "# 5 m/s, 100 M decisions, 300 forests (1,500 drones) per policy",
                      "one-pass mirror-equivariant", "from the one-pass teacher", "one pass", condition_4)

if __name__ == "__main__":
    main()
