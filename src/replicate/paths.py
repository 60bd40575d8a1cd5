"""Where each stage reads and writes, relative to the repository root (see dvc.yaml)."""

from __future__ import annotations

import csv
import io
import json
import os
import shutil
import tempfile
from contextlib import contextmanager
from pathlib import Path

DATA = Path("data")
REPORTS = Path("reports")
CHECKPOINTS = Path(".checkpoints")
"""resumable training state; not a DVC output, so a killed stage finds it again"""


def tag(speed: float) -> str:
    """'3ms' for 3.0 m/s."""
    return f"{speed:g}ms"


def forests_file(split: str) -> Path:
    """data/forests/{train,validation,evaluation}.npz"""
    return DATA / "forests" / f"{split}.npz"


def model_dir(name: str, speed: float) -> Path:
    """data/models/{teacher,student_pretrain,student}_<v>ms"""
    return DATA / "models" / f"{name}_{tag(speed)}"


def curve_file(name: str, speed: float) -> Path:
    """reports/curves/<stage>_<v>ms.csv: learning curve"""
    return REPORTS / "curves" / f"{name}_{tag(speed)}.csv"


def training_record(name: str, speed: float) -> Path:
    """reports/training/<stage>_<v>ms.json: interactions and wall time"""
    return REPORTS / "training" / f"{name}_{tag(speed)}.json"


def eval_file(kind: str, speed: float) -> Path:
    """reports/eval/<kind>_<v>ms.json: evaluation metrics"""
    return REPORTS / "eval" / f"{kind}_{tag(speed)}.json"


def density_file(speed: float) -> Path:
    """reports/density/<v>ms.json: success rate against forest density"""
    return REPORTS / "density" / f"{tag(speed)}.json"


def trajectory_file(kind: str, speed: float) -> Path:
    """data/trajectories/<kind>_<v>ms.npz: trajectories for the figures"""
    return DATA / "trajectories" / f"{kind}_{tag(speed)}.npz"


def checkpoint_dir(name: str, speed: float) -> Path:
    return CHECKPOINTS / f"{name}_{tag(speed)}"


def require(path: Path, stage: str) -> Path:
    """Stop with the stage to run first when an input is missing.

    :param path: the input
    :param stage: the DVC stage that produces it
    :return: ``path``
    """
    if not path.exists():
        raise SystemExit(f"error: {path} not found; run `dvc repro {stage}` first")
    return path


def write_json(path: Path, data: dict) -> None:
    """Write JSON atomically."""
    write_text(path, json.dumps(data, indent=2) + "\n")


def write_text(path: Path, text: str) -> None:
    """Write a text file atomically."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.NamedTemporaryFile("w", dir=path.parent, suffix=".tmp", delete=False) as f:
        f.write(text)
    os.replace(f.name, path)


def write_csv(path: Path, rows: list[dict]) -> None:
    """Write rows of equal keys as CSV atomically (learning curves: DVC plots)."""
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=list(rows[0]) if rows else [])
    writer.writeheader()
    writer.writerows(rows)
    write_text(path, out.getvalue())


@contextmanager
def atomic_folder(path: Path):
    """Yield a temporary folder beside ``path`` that replaces ``path`` once the block succeeds.

    An interrupted or failed write leaves the old folder (or none), never a half-written one.

    :param path: the folder to write
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(dir=path.parent, prefix=f".{path.name}."))
    try:
        yield tmp
        if path.exists():
            shutil.rmtree(path)
        os.replace(tmp, path)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
