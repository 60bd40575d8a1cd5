"""The 5 m/s mirror-equivariant teacher (75 M decisions), and its student, over 300 forests (evaluation forests, seeds 1001 and 1002): conditions 1, 2, 4 and 5 of the rule in
README.md, against main's recipe's three 5 m/s draws (the shipped teacher,
../hardware/chain_5ms_fixed_seed1/, ../hardware/chain_5ms_session46/), and training success per
4 M decisions against the shipped teacher's. Condition 3 is ``../activation/teacher_actions.py``'s
output (teacher_actions.txt).

    python reports/exploration/mirror/compare.py     # from the repository root
"""

import json
import runpy
from pathlib import Path

HERE = Path(__file__).parent
# Loaded by path: several exploration folders hold a compare.py.
scratch = runpy.run_path(str(HERE.parent.parent / "noise_scratch" / "compare.py"), run_name="scratch")
MAIN_SECONDS = 4666.0  # condition 4: main's recipe, 100 M decisions alone on 2 threads, Zen 3 (../../noise_scratch/)
MAX_TIME_RATIO = 1.05


def condition_4() -> None:
    seconds = json.loads((HERE / "scores" / "record_teacher_5ms.json").read_text())["wall_time_s"]
    ratio = seconds / MAIN_SECONDS
    print(f"condition 4: {seconds:,.0f} s for 75 M decisions, {ratio:.3f} times main's {MAIN_SECONDS:,.0f} s for 100 M; "
          f"at most {MAX_TIME_RATIO} asked: {'met' if ratio <= MAX_TIME_RATIO else 'NOT met'}")


def main() -> None:
    scratch["report"](HERE, "# 5 m/s, 300 forests (1,500 drones) per policy; the symmetric teacher 75 M decisions, main's 100 M",
                      "mirror-equivariant, 75 M", "from the mirror-equivariant teacher", "symmetric", condition_4)


if __name__ == "__main__":
    main()
