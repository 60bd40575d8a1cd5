"""Table II: our rows beside the paper's, and speeds not evaluated yet."""

import json

import pytest

from replicate.evaluation.table2 import meets_paper, table_rows, to_csv, to_markdown
from replicate.paths import eval_file


def write_eval(root, kind, speed, successes, mean_vx=2.5):
    metrics = {"success_rate": successes / 500, "success_ci95": [0.1, 0.2], "mean_vx": mean_vx,
               "std_vx": 0.4, "max_vx": 6.0, "n_drones": 500,
               "failures": {"cylinder": 500 - successes, "drone": 0, "out_of_map": 0,
                            "time_out": 0}}
    path = root / eval_file(kind, speed)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(metrics))


def test_a_speed_not_evaluated_keeps_the_papers_numbers(tmp_path):
    write_eval(tmp_path, "teacher", 3.0, 400)
    write_eval(tmp_path, "student", 3.0, 300)
    rows = table_rows([3.0, 5.0], tmp_path)
    assert [r["evaluated"] for r in rows] == [True, True, False, False]
    assert rows[1]["success_rate"] == 80.0 and rows[1]["paper_success_rate"] == 98.4
    table = to_markdown(rows)
    assert "| 3 m/s | State-based (teacher) | 2.50 ± 0.40 | 2.80 ± 0.54 | 80.0" in table
    assert "| 5 m/s | Vision-based (student) | not trained yet | 4.47 ± 1.23 | – | 79.6" in table
    assert to_csv(rows).splitlines()[0].startswith("target_vx,policy,evaluated,mean_vx")


@pytest.mark.parametrize("successes, mean_vx, expected", [
    (492, 2.80, (True, True)),     # 98.4 % is the paper's rate: met
    (491, 2.80, (False, True)),    # 98.2 %: missed
    (500, 2.52, (True, True)),     # 10 % below the paper's 2.80 m/s: met
    (500, 2.51, (True, False)),    # just beyond 10 % below
    (500, 3.09, (True, False)),    # just beyond 10 % above
])
def test_meets_the_paper_at_its_rate_and_within_ten_percent_of_its_speed(
        tmp_path, successes, mean_vx, expected):
    write_eval(tmp_path, "teacher", 3.0, successes, mean_vx)
    teacher = table_rows([3.0], tmp_path)[1]
    assert meets_paper(teacher) == expected
    met = " / ".join("yes" if x else "no" for x in expected)
    assert to_markdown([teacher]).rstrip().endswith(f"| {met} |")
