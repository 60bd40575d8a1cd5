"""The dagger@v stage as params.yaml has it, keeping the student of every validated iteration.

    python reports/exploration/dagger_selection/dagger_snapshots.py 5 OUT

Runs the stage's own code on the shipped teacher and pre-trained student (1 torch thread, as the
shipped DAggers ran) with its checkpoint in OUT/checkpoint (resumable), and saves the student at
each validation as a policy folder OUT/snapshots/iter_<i>, which `replicate evaluate --policy`
accepts. Writes OUT/curve.csv and OUT/record.json at the end; main's data/ is not touched.
"""

import json
import sys
from pathlib import Path

import replicate.training.dagger as dagger
from replicate import paths
from replicate.cli import _worlds, dagger_stage_fingerprint, set_threads
from replicate.config import load_params
from replicate.policies import load_policy
from replicate.world.forest import Forests

v, out = float(sys.argv[1]), Path(sys.argv[2])
params = load_params("params.yaml")
set_threads(1)
teacher = load_policy(paths.model_dir("teacher", v))
student = load_policy(paths.model_dir("student_pretrain", v))
train = Forests.load(paths.forests_file("train"))
validation = Forests.load(paths.forests_file("validation"))
train_config, eval_config = _worlds(params, v)
fingerprint = dagger_stage_fingerprint(params, v, teacher, student)  # the stage's run

save_checkpoint = dagger._save


def save_with_snapshot(path, fingerprint, iteration, student, *rest):
    """The stage's checkpoint, and the student of this validated iteration beside it."""
    student.save(out / "snapshots" / f"iter_{iteration:03d}")
    save_checkpoint(path, fingerprint, iteration, student, *rest)


(out / "snapshots").mkdir(parents=True, exist_ok=True)
dagger._save = save_with_snapshot
best, curve, record = dagger.run_dagger(teacher, student, params.dagger, params.beta, train_config,
                                        train, eval_config, validation, params.seed,
                                        out / "checkpoint", fingerprint)
paths.write_csv(out / "curve.csv", curve)
paths.write_json(out / "record.json", record)
print(json.dumps(record))
