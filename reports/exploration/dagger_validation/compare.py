"""The probe's students against the shipped ones over 300 forests, and the rule's verdict.

    python reports/exploration/dagger_validation/compare.py [SCORES] > OUT

SCORES is the variant's folder beside this file: ``scores`` (500 drones in the 20 validation
forests, compare.txt, the default) or ``scores_100_forests`` (compare_100_forests.txt).
"""

import json
import sys
from pathlib import Path

HERE = Path(__file__).parent
SCORES = HERE / (sys.argv[1] if len(sys.argv) > 1 else "scores")
SHIPPED = HERE / "shipped_before"  # main at e93927a; reports/ now holds the adopted students
THRESHOLD = 0.9038  # README: shipped 91.53 % minus the 1.15-point half-width, set before scoring


def scores(table: Path, fresh: str) -> list[dict]:
    """The evaluation-forest score and the two fresh draws (seeds 1001, 1002)."""
    return [json.loads(p.read_text()) for p in
            (table, *(Path(fresh.format(seed=s)) for s in (1001, 1002)))]


def row(name: str, runs: list[dict]) -> tuple[float, str]:
    rate = sum(r["success_rate"] for r in runs) / len(runs)
    failures = {k: sum(r["failures"][k] for r in runs) for k in runs[0]["failures"]}
    vx = " / ".join(f"{r['mean_vx']:.2f}" for r in runs)
    return rate, (f"{name}: " + " / ".join(f"{100 * r['success_rate']:.1f}" for r in runs)
                  + f" % -> {100 * rate:.2f} % over 1,500 drones; mean v_x {vx} m/s; failures {failures}")


new_total, old_total = [], []
for v in (3, 5, 7):
    record = json.loads((SCORES / f"record_dagger_{v}ms.json").read_text())
    shipped = json.loads((SHIPPED / f"record_dagger_{v}ms.json").read_text())
    print(f"{v} m/s: kept iteration {record['best_iteration']} (validation "
          f"{record['best_validation_success_rate']:.3f} on 500 drones), shipped "
          f"{shipped['best_iteration']} ({shipped['best_validation_success_rate']:.2f} on 100 drones, 20 forests)")
    rate, text = row(f"  {SCORES.name}", scores(SCORES / f"student_{v}ms.json",
                                                       str(SCORES / f"student_{v}ms_seed{{seed}}.json")))
    new_total.append(rate)
    print(text)
    rate, text = row("  shipped", scores(SHIPPED / f"student_{v}ms.json",
                                         str(SHIPPED / f"student_{v}ms_seed{{seed}}.json")))
    old_total.append(rate)
    print(text)
new, old = sum(new_total) / 3, sum(old_total) / 3
print(f"over 4,500 drones: {SCORES.name} {100 * new:.2f} %, shipped {100 * old:.2f} %; "
      f"rule: adopt if at least {100 * THRESHOLD:.2f} % -> {'adopt' if new >= THRESHOLD else 'not adopted'}")
