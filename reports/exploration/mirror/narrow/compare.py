"""The 5 m/s teacher with two narrow mirror passes ([180, 180], 100 M decisions), and its student,
over 300 forests (evaluation forests, seeds 1001 and 1002): conditions 1, 2, 4 and 5 of the rule in
README.md, against main's recipe's three 5 m/s draws (the shipped teacher,
../../hardware/chain_5ms_fixed_seed1/, ../../hardware/chain_5ms_session46/), and training success
per 4 M decisions against the shipped teacher's. Condition 3 is ``../../activation/teacher_actions.py``'s
output (teacher_actions.txt); condition 4 reads ``../cost.py``'s output (cost_before.txt, cost_after.txt).

    python reports/exploration/mirror/narrow/compare.py     # from the repository root
"""

import runpy
from pathlib import Path

HERE = Path(__file__).parent
# Loaded by path: several exploration folders hold a compare.py.
scratch = runpy.run_path(str(HERE.parent.parent / "noise_scratch" / "compare.py"), run_name="scratch")
one_pass = runpy.run_path(str(HERE.parent / "one_pass" / "compare.py"), run_name="one_pass")


def main() -> None:
    scratch["report"](HERE, "# 5 m/s, 100 M decisions, 300 forests (1,500 drones) per policy",
                      "two passes of [180, 180]", "from the narrow two-pass teacher", "narrow",
                      lambda: one_pass["condition_4"](HERE, "two passes of [180, 180]"))


if __name__ == "__main__":
    main()
