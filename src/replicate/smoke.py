"""Run the real dvc.yaml end to end on the tiny configuration, in a copy of the repository.

``replicate smoke`` copies the working tree (tracked and untracked, not ignored files) to a
temporary folder, swaps in ``params-tiny.yaml`` as ``params.yaml``, runs ``dvc repro`` there
and checks that every stage ran and every table row and figure exists. Nothing in the
original tree changes.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import yaml

STAGES = ["forests", "teacher", "student_pretrain", "dagger", "evaluate", "density", "table2",
          "figures"]
FIGURES = ["fig3_training_forest", "fig4_depth_minpool", "fig5_student_trajectories",
           "fig6_teacher_avoidance", "fig7_teacher_vs_student", "training_curves",
           "success_vs_density"]


def _run(cmd: list[str], cwd: Path, env: dict) -> str:
    done = subprocess.run(cmd, cwd=cwd, env=env, text=True, capture_output=True)
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({done.returncode}):\n"
                           f"{done.stdout[-4000:]}\n{done.stderr[-4000:]}")
    return done.stdout


def copy_repository(source: Path, dest: Path) -> None:
    """Copy the files git tracks or would track (not the ignored ones) from ``source``."""
    files = subprocess.run(["git", "ls-files", "-co", "--exclude-standard", "-z"], cwd=source,
                           capture_output=True, check=True).stdout.decode().split("\0")
    for name in filter(None, files):
        src = source / name
        if src.is_file():
            (dest / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / name)


def environment() -> dict:
    """This interpreter's scripts (replicate, dvc) first on PATH; git identity for the copy."""
    bindir = str(Path(sys.executable).parent)
    return {**os.environ, "PATH": bindir + os.pathsep + os.environ.get("PATH", ""),
            "MPLBACKEND": "Agg", "GIT_AUTHOR_NAME": "smoke", "GIT_AUTHOR_EMAIL": "smoke@local",
            "GIT_COMMITTER_NAME": "smoke", "GIT_COMMITTER_EMAIL": "smoke@local",
            "DVC_NO_ANALYTICS": "1"}


def run_tiny_pipeline(dest: Path, source: Path = Path(".")) -> dict:
    """Copy, swap in the tiny parameters, ``dvc repro``, and check the outputs.

    :param dest: an empty folder for the copy
    :param source: the repository root
    :return: what was checked: stages run, Table II rows, figures
    :raises RuntimeError: when a stage, a table row or a figure is missing
    """
    source = source.resolve()
    if not (source / "dvc.yaml").exists():
        raise RuntimeError(f"{source} has no dvc.yaml: run from the repository root")
    env = environment()
    copy_repository(source, dest)
    shutil.copy2(source / "params-tiny.yaml", dest / "params.yaml")
    _run(["git", "init", "-q"], dest, env)
    _run(["git", "add", "-A"], dest, env)
    _run(["git", "commit", "-qm", "tiny pipeline"], dest, env)
    _run(["dvc", "repro"], dest, env)

    lock = yaml.safe_load((dest / "dvc.lock").read_text())["stages"]
    speeds = yaml.safe_load((dest / "params.yaml").read_text())["speeds"]
    expected = ["forests", "table2", "figures"] + [f"{s}@{v}" for s in STAGES[1:6]
                                                  for v in speeds]
    missing = [s for s in expected if s not in lock]
    table = (dest / "reports" / "table2.md").read_text().splitlines()
    rows = [line for line in table if line.startswith("| ") and "m/s |" in line]
    figures = [f for f in FIGURES if (dest / "reports" / "figures" / f"{f}.png").stat().st_size > 0
               ] if (dest / "reports" / "figures").exists() else []
    problems = []
    if missing:
        problems.append(f"stages missing from dvc.lock: {missing}")
    if len(rows) != 2 * len(speeds):
        problems.append(f"Table II has {len(rows)} rows, expected {2 * len(speeds)}")
    if len(figures) != len(FIGURES):
        problems.append(f"figures missing: {sorted(set(FIGURES) - set(figures))}")
    if _run(["dvc", "status", "--json"], dest, env).strip() not in ("{}", ""):
        problems.append("dvc status is not clean after dvc repro")
    if problems:
        raise RuntimeError("; ".join(problems))
    return {"stages": sorted(lock), "table_rows": len(rows), "figures": figures}


def main(keep: str | None = None) -> None:
    """Entry point of ``replicate smoke``."""
    if keep:
        dest = Path(keep)
        dest.mkdir(parents=True, exist_ok=False)
        result = run_tiny_pipeline(dest)
    else:
        with tempfile.TemporaryDirectory(prefix="replicate-smoke-") as tmp:
            result = run_tiny_pipeline(Path(tmp))
    print(json.dumps(result, indent=2))
