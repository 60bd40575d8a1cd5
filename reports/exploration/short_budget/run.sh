#!/usr/bin/env bash
# Shorter teacher budgets with the shipped recipe's final anneal: the shipped run's resumable
# checkpoints at 32 M (3, 5 m/s) and 46 M (7 m/s) decisions, continued with Adam's step size falling
# linearly to 0 over the last 20 M decisions up to teacher.total_timesteps (every other setting as
# main's params.yaml, so each is the stage's run with that budget up to the checkpoint's own draw).
# The three side by side on 1 torch thread each, in a clone of main; then each teacher is scored on
# the evaluation forests (evaluate@v's seed) and on fresh forests (seeds 1001, 1002); then the students
# (DAgger from each short teacher, the three side by side on 1 thread each), scored the same way.
# Run again with the same clone folder to resume: teachers and DAggers go on from their checkpoints.
# A speed whose teacher is committed in $here/teachers_<budget>/ is not trained again: the committed
# policy goes into the clone, and its committed scores and record stand (only its student is trained).
# Usage: [DRAW=b] bash reports/exploration/short_budget/run.sh CLONE [BUDGET_3_5 [BUDGET_7]]
#   budgets in decisions, default 52000000 66000000 (BUDGET_7 defaults to BUDGET_3_5 when only it is given);
#   DRAW names another draw of the same budgets (its files are tagged e.g. 85Mb), so its teachers train
#   again from the same checkpoints and nothing of the first draw is overwritten.
# A teacher run cut off by a lost clone resumes on a new clone from $here/checkpoints_<tag>/teacher_<v>ms/
# (model.zip, state.json, vecnormalize.pkl of the old clone's .checkpoints/, committed by hand).
# Each finished teacher is copied into $here/teachers_<tag>/ (commit it), so a later clone reuses it.
set -euo pipefail
main=$(cd "$(dirname "$0")/../../.." && pwd)
# for committed_checkpoint (this script's own side_by_side and score below replace lib.sh's, since each
# budget has its own params file and scores folder)
source "$main/reports/exploration/lib.sh"
here=reports/exploration/short_budget
clone=$1
budget_3_5=${2:-52000000}
budget_7=${3:-${2:-66000000}}
budget() { [ "$1" = 7 ] && echo "$budget_7" || echo "$budget_3_5"; }  # of speed $1
tag() { echo "$(( $(budget "$1") / 1000000 ))M${DRAW:-}"; }
if [ ! -d "$clone" ]; then
  git clone -q "$main" "$clone"
  for v in 3 5 7; do
    mkdir -p "$clone/.checkpoints/teacher_${v}ms"
    saved="$main/$here/checkpoints_$(tag "$v")/teacher_${v}ms"  # where a lost clone's run was saved
    if [ -d "$saved" ]; then
      cp "$saved"/{model.zip,state.json,vecnormalize.pkl} "$clone/.checkpoints/teacher_${v}ms/"
    else  # the checkpoints of commit 8cf28c5: 32 / 32 / 46 M decisions
      committed_checkpoint 8cf28c5 "reports/exploration/ppo_epochs/retraining/checkpoints/teacher_${v}ms" \
        "$clone/.checkpoints/teacher_${v}ms"
    fi
  done
fi
cd "$clone"
export PYTHONPATH="$clone/src"
for v in 3 5 7; do
  sed -e 's/^threads: 2 /threads: 1 /' \
    -e "s/^  total_timesteps: 100000000 /  total_timesteps: $(budget "$v") /" params.yaml \
    > "params-$(tag "$v").yaml"
done
# Run stage $1 for speeds $2... side by side; a failed one stops the script (a plain `wait`
# would not, and the shipped policy of the clone would then be scored under this budget's name).
side_by_side() {
  local stage=$1 pids=() v pid
  shift
  for v in "$@"; do
    replicate --params "params-$(tag "$v").yaml" "$stage" --speed "$v" >> "${stage}_$v.log" 2>&1 &
    pids+=($!)
  done
  for pid in "${pids[@]}"; do wait "$pid"; done
}
to_train=()
for v in 3 5 7; do
  committed="$main/$here/teachers_$(tag "$v")/teacher_${v}ms"
  if [ -d "$committed" ]; then
    rm -rf "data/models/teacher_${v}ms" && cp -r "$committed" "data/models/teacher_${v}ms"
  else
    to_train+=("$v")
  fi
done
side_by_side teacher "${to_train[@]}"
# Score policy $1 (teacher or student) at speed $2: the evaluation forests, then fresh ones.
score() {
  bash "$main/reports/exploration/evaluate_fresh.sh" "data/models/$1_$2ms" "$2" "$main/$here/scores/$1_$2ms_$(tag "$2")"
}
for v in "${to_train[@]}"; do
  score teacher "$v"
  cp "reports/training/teacher_${v}ms.json" "$main/$here/scores/record_teacher_${v}ms_$(tag "$v").json"
  cp "reports/curves/teacher_${v}ms.csv" "$main/$here/scores/curve_teacher_${v}ms_$(tag "$v").csv"
  # last, once scored and recorded: a later run (or a new clone) then trains only this student
  mkdir -p "$main/$here/teachers_$(tag "$v")"
  cp -r "data/models/teacher_${v}ms" "$main/$here/teachers_$(tag "$v")/"
done
# Students: DAgger from each short teacher and the shipped pre-trained student.
side_by_side dagger 3 5 7
for v in 3 5 7; do
  score student "$v"
  m=$(tag "$v")
  cp "reports/training/dagger_${v}ms.json" "$main/$here/scores/record_dagger_${v}ms_$m.json"
  cp "reports/curves/dagger_${v}ms.csv" "$main/$here/scores/curve_dagger_${v}ms_$m.csv"
done
