"""The DVC pipeline: the tiny configuration end to end, stage order, ablations, bad input, resume."""

import json
import shutil
import signal
import subprocess
import time
from pathlib import Path

import pytest
import yaml

from replicate.smoke import FIGURES, copy_repository, environment, run_tiny_pipeline

ROOT = Path(__file__).resolve().parents[1]
SPEEDS = [3, 5, 7]


def git_copy(dest: Path, params: dict | None = None) -> Path:
    """A git repository holding this one's files without the committed pipeline outputs."""
    copy_repository(ROOT, dest)
    shutil.rmtree(dest / "data", ignore_errors=True)
    text = (ROOT / "params-tiny.yaml").read_text() if params is None else yaml.safe_dump(params)
    (dest / "params.yaml").write_text(text)
    env = environment()
    for cmd in (["git", "init", "-q"], ["git", "add", "-A"], ["git", "commit", "-qm", "copy"]):
        subprocess.run(cmd, cwd=dest, env=env, check=True, capture_output=True)
    return dest


def run(cmd, cwd, check=True, **kwargs):
    return subprocess.run(cmd, cwd=cwd, env=environment(), text=True, capture_output=True,
                          check=check, **kwargs)


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    dest = tmp_path_factory.mktemp("tiny")
    result = run_tiny_pipeline(dest, ROOT)
    return dest, result


@pytest.mark.slow
def test_tiny_pipeline_runs_every_stage(tiny):
    dest, result = tiny
    assert result["table_rows"] == 6 and result["figures"] == FIGURES
    for kind in ("teacher", "student"):
        for v in SPEEDS:
            m = json.loads((dest / f"reports/eval/{kind}_{v}ms.json").read_text())
            assert m["n_drones"] == 10 and 0 <= m["success_rate"] <= 1
            assert m["success_ci95"][0] <= m["success_rate"] <= m["success_ci95"][1]
            assert sum(m["failures"].values()) + m["successes"] == m["n_drones"]
    assert "| 3 m/s | State-based (teacher) |" in (dest / "reports/table2.md").read_text()
    for v in SPEEDS:
        rows = json.loads((dest / f"reports/density/{v}ms.json").read_text())["results"]
        assert sorted((r["kind"], r["density"]) for r in rows) == [
            ("student", 0.02), ("student", 0.06), ("teacher", 0.02), ("teacher", 0.06)]


@pytest.mark.slow
def test_beta_ablation_changes_only_dagger_onward(tiny):
    dest, _ = tiny
    run(["git", "add", "-A"], dest)
    run(["git", "commit", "-qm", "tiny results"], dest)
    out = run(["dvc", "exp", "run", "--temp", "-S", "beta=0.95"], dest).stdout
    ran = {line.split("'")[1] for line in out.splitlines() if line.startswith("Running stage")}
    assert ran == ({f"{stage}@{v}" for stage in ("dagger", "evaluate", "density") for v in SPEEDS}
                   | {"table2", "figures"})
    assert run(["git", "status", "--porcelain"], dest).stdout == ""  # the workspace is untouched


def test_dry_run_lists_the_stages_in_order(tmp_path):
    dest = git_copy(tmp_path)
    # --force: without outputs on disk a plain --dry trips over DVC bug #9021.
    dry = run(["dvc", "repro", "--dry", "--force"], dest).stdout
    stages = [line.split("'")[1] for line in dry.splitlines() if line.startswith("Running stage")]
    base = [s.split("@")[0] for s in stages]
    order = ["forests", "teacher", "student_pretrain", "dagger", "evaluate", "density", "table2",
             "figures"]
    assert set(base) == set(order) and len(stages) == 3 + 5 * len(SPEEDS)
    first = {name: base.index(name) for name in order}
    for v in SPEEDS:
        assert stages.index(f"teacher@{v}") < stages.index(f"dagger@{v}")
        assert stages.index(f"student_pretrain@{v}") < stages.index(f"dagger@{v}")
        assert stages.index(f"dagger@{v}") < stages.index(f"evaluate@{v}")
        assert stages.index(f"dagger@{v}") < stages.index(f"density@{v}")
    assert first["forests"] == 0 and base[-2:] == ["table2", "figures"]


def test_stage_without_its_inputs_names_the_stage_to_run(tmp_path):
    dest = git_copy(tmp_path)
    done = run(["replicate", "teacher", "--speed", "5"], dest, check=False)
    assert done.returncode != 0 and "run `dvc repro forests` first" in done.stderr
    run(["replicate", "forests"], dest)
    done = run(["replicate", "dagger", "--speed", "5"], dest, check=False)
    assert done.returncode != 0 and "run `dvc repro teacher@5` first" in done.stderr
    done = run(["replicate", "evaluate", "--policy", "data/models/student_5ms", "--out", "x.json"],
               dest, check=False)
    assert done.returncode != 0 and "not a policy folder" in done.stderr


@pytest.mark.parametrize("section, key, value, match", [
    ("teacher", "learning_rate", -1.0, r"teacher.learning_rate must be in \(0"),
    ("dagger", "iterations", 0, r"dagger.iterations must be in \[1"),
    ("dagger", "horizon", "long", "dagger.horizon must be a number"),
    (None, "beta", 1.5, r"beta must be in \[0, 1\]"),
    ("teacher", "n_epoch", 3, "teacher: unknown key"),
    ("teacher", "curriculum_timesteps", 10**9,
     r"teacher.curriculum_timesteps must be in \[0, teacher.total_timesteps"),
    ("teacher", "learning_rate_settle_timesteps", 10**9,
     r"teacher.learning_rate_settle_timesteps must be in \[0, teacher.total_timesteps"),
    ("teacher", "learning_rate_decay_timesteps", 1_500,
     r"teacher.learning_rate_decay_timesteps must be in \[0, teacher.total_timesteps - "
     r"teacher.learning_rate_settle_timesteps = 1000\]"),
    ("teacher", "learning_rate_start", 0.0, r"teacher.learning_rate_start must be in \(0"),
    ("teacher", "restart_together_share", 1.5, r"teacher.restart_together_share must be in \[0, 1\]"),
    ("teacher", "log_std_fixed", 1, "teacher.log_std_fixed must be true or false, got 1"),
])
def test_bad_params_stop_before_training(tmp_path, section, key, value, match):
    params = yaml.safe_load((ROOT / "params-tiny.yaml").read_text())
    (params[section] if section else params)[key] = value
    (tmp_path / "params.yaml").write_text(yaml.safe_dump(params))
    done = run(["replicate", "teacher", "--speed", "3"], tmp_path, check=False)
    assert done.returncode != 0
    import re
    assert re.search(match, done.stderr), done.stderr
    assert not (tmp_path / "data").exists()


def test_a_raised_budget_continues_the_run_and_a_lowered_one_starts_over(tmp_path):
    params = yaml.safe_load((ROOT / "params-tiny.yaml").read_text())
    params["teacher"].update(total_timesteps=3_000, n_envs=2, n_steps=100, batch_size=500,
                             learning_rate_start=1e-3, learning_rate_settle_timesteps=2_000,
                             learning_rate_decay_timesteps=1_000)
    dest = git_copy(tmp_path, params)
    run(["replicate", "forests"], dest)
    curve_file = dest / "reports/curves/teacher_3ms.csv"

    def teacher(total: int) -> tuple[str, dict, list[str]]:
        params["teacher"]["total_timesteps"] = total
        (dest / "params.yaml").write_text(yaml.safe_dump(params))
        done = run(["replicate", "teacher", "--speed", "3"], dest)
        record = json.loads((dest / "reports/training/teacher_3ms.json").read_text())
        return done.stdout + done.stderr, record, curve_file.read_text().splitlines()

    _, first, first_curve = teacher(3_000)
    log, raised, raised_curve = teacher(6_000)
    assert "resuming from 3,000" in log
    assert (first["interactions"], raised["interactions"]) == (3_000, 6_000)
    assert raised_curve[:len(first_curve)] == first_curve and len(raised_curve) > len(first_curve)
    assert raised["wall_time_s"] >= first["wall_time_s"]
    from stable_baselines3 import PPO
    model = PPO.load(dest / ".checkpoints/teacher_3ms/model.zip", device="cpu")
    # Halfway through the raised run 3,000 decisions are done, past the 2,000 that settle.
    assert model.lr_schedule(0.5) == pytest.approx(3e-4)
    # ...and the decay spans the raised run's last 1,000: 500 of them are left at 5,500.
    assert model.lr_schedule(500 / 6_000) == pytest.approx(1.5e-4)
    params["teacher"]["learning_rate_decay_timesteps"] = 0
    log, lowered, lowered_curve = teacher(2_000)
    assert "resuming" not in log and lowered["interactions"] == 2_000
    assert len(lowered_curve) < len(first_curve)


def test_killed_training_resumes_from_its_checkpoint(tmp_path):
    params = yaml.safe_load((ROOT / "params-tiny.yaml").read_text())
    params["teacher"].update(total_timesteps=8_000, n_envs=2, n_steps=100, batch_size=500)
    dest = git_copy(tmp_path, params)
    run(["replicate", "forests"], dest)
    proc = subprocess.Popen(["replicate", "teacher", "--speed", "3"], cwd=dest,
                            env=environment(), stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    state = dest / ".checkpoints/teacher_3ms/state.json"
    deadline = time.time() + 120
    while not state.exists() and time.time() < deadline and proc.poll() is None:
        time.sleep(0.2)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert state.exists(), "no checkpoint was written"
    assert not (dest / "data/models/teacher_3ms").exists()  # nothing half-written
    done_before = json.loads(state.read_text())["interactions"]
    assert 0 < done_before < 8_000
    finished = run(["replicate", "teacher", "--speed", "3"], dest)
    assert f"resuming from {done_before:,}" in finished.stdout + finished.stderr
    record = json.loads((dest / "reports/training/teacher_3ms.json").read_text())
    assert record["interactions"] >= 8_000
    assert (dest / "data/models/teacher_3ms/meta.json").exists()
