"""Table II: our rows beside the paper's, and speeds not evaluated yet."""

import json

from replicate.evaluation.table2 import table_rows, to_csv, to_markdown
from replicate.paths import eval_file


def write_eval(root, kind, speed, successes):
    metrics = {"success_rate": successes / 500, "success_ci95": [0.1, 0.2], "mean_vx": 2.5,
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
