"""Table II: our evaluation beside the paper's numbers."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path

from replicate.paths import eval_file

PAPER = {  # Table II: (mean v_x, std v_x, success rate %, max v_x)
    (3.0, "student"): (2.77, 0.49, 86.6, 6.14), (3.0, "teacher"): (2.80, 0.54, 98.4, 8.81),
    (5.0, "student"): (4.47, 1.23, 79.6, 14.53), (5.0, "teacher"): (4.67, 1.05, 96.0, 9.49),
    (7.0, "student"): (5.17, 1.68, 78.4, 13.40), (7.0, "teacher"): (5.49, 1.54, 94.6, 13.38),
}
NAMES = {"student": "Vision-based (student)", "teacher": "State-based (teacher)"}
VX_TOLERANCE = 0.10  # the replication issue's target: mean v_x within 10 % of the paper's


def meets_paper(row: dict) -> tuple[bool | None, bool | None]:
    """Whether an evaluated row reaches the paper: success rate at least the paper's, mean v_x
    within 10 % of it; None where the paper gives no number.

    :param row: a row of :func:`table_rows`
    :return: (success rate met, mean v_x met)
    """
    sr = None if row["paper_success_rate"] is None else row["success_rate"] >= row["paper_success_rate"]
    vx = (None if row["paper_mean_vx"] is None
          else abs(row["mean_vx"] - row["paper_mean_vx"]) <= VX_TOLERANCE * row["paper_mean_vx"])
    return sr, vx


def table_rows(speeds: list[float], root: Path = Path(".")) -> list[dict]:
    """One row per (speed, policy), ours and the paper's; a speed not evaluated yet gets the
    paper's numbers only, with ``evaluated`` False.

    :param speeds: target speeds
    :param root: repository root holding reports/eval
    :return: rows in the paper's order
    """
    rows = []
    for speed in speeds:
        for kind in ("student", "teacher"):
            paper = dict(zip(("paper_mean_vx", "paper_std_vx", "paper_success_rate", "paper_max_vx"),
                             PAPER.get((speed, kind), (None,) * 4)))
            row = {"target_vx": speed, "policy": NAMES[kind]}
            path = root / eval_file(kind, speed)
            if not path.exists():
                rows.append({**row, "evaluated": False, **paper})
                continue
            m = json.loads(path.read_text())
            row.update({
                "evaluated": True,
                "mean_vx": m["mean_vx"], "std_vx": m["std_vx"],
                "paper_mean_vx": paper["paper_mean_vx"], "paper_std_vx": paper["paper_std_vx"],
                "success_rate": 100 * m["success_rate"],
                "success_ci95_low": 100 * m["success_ci95"][0],
                "success_ci95_high": 100 * m["success_ci95"][1],
                "paper_success_rate": paper["paper_success_rate"],
                "max_vx": m["max_vx"], "paper_max_vx": paper["paper_max_vx"],
                "n_drones": m["n_drones"], **{f"fail_{k}": v for k, v in m["failures"].items()},
            })
            row["meets_success_rate"], row["meets_mean_vx"] = meets_paper(row)
            rows.append(row)
    return rows


def _num(x, fmt: str) -> str:
    return "–" if x is None else format(x, fmt)


def _yes_no(x: bool | None) -> str:
    return "–" if x is None else ("yes" if x else "no")


def to_markdown(rows: list[dict]) -> str:
    """Table II in Markdown, ours beside the paper's."""
    lines = [
        "| Target v_x | Policy | Mean v_x [m/s] | Paper | SR [%] (95% CI) | Paper | Max v_x [m/s] "
        "| Paper | Failures: cylinder / drone / out of map / time-out | Meets the paper: SR / mean v_x |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        paper_mean = (None if r["paper_mean_vx"] is None
                      else f"{r['paper_mean_vx']:.2f} ± {r['paper_std_vx']:.2f}")
        if not r["evaluated"]:
            lines.append(
                f"| {r['target_vx']:g} m/s | {r['policy']} | not trained yet | {paper_mean or '–'} "
                f"| – | {_num(r['paper_success_rate'], '.1f')} | – "
                f"| {_num(r['paper_max_vx'], '.2f')} | – | – |")
            continue
        lines.append(
            f"| {r['target_vx']:g} m/s | {r['policy']} | {r['mean_vx']:.2f} ± {r['std_vx']:.2f} "
            f"| {paper_mean or '–'} | {r['success_rate']:.1f} "
            f"({r['success_ci95_low']:.1f}–{r['success_ci95_high']:.1f}) "
            f"| {_num(r['paper_success_rate'], '.1f')} | {r['max_vx']:.2f} "
            f"| {_num(r['paper_max_vx'], '.2f')} | {r['fail_cylinder']} / {r['fail_drone']} / "
            f"{r['fail_out_of_map']} / {r['fail_time_out']} of {r['n_drones']} "
            f"| {_yes_no(r['meets_success_rate'])} / {_yes_no(r['meets_mean_vx'])} |")
    return "\n".join(lines) + "\n"


def to_csv(rows: list[dict]) -> str:
    out = io.StringIO()
    fields = max((list(r) for r in rows), key=len)  # an evaluated row has every column
    writer = csv.DictWriter(out, fieldnames=fields)
    writer.writeheader()
    writer.writerows(rows)
    return out.getvalue()
