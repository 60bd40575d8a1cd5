#!/usr/bin/env bash
# Shorter teacher budgets with the shipped recipe's final anneal: the shipped run's resumable
# checkpoints at 32 M (3, 5 m/s) and 46 M (7 m/s) decisions, continued for 20 M more with Adam's
# step size falling linearly to 0 (teacher.total_timesteps 52 M and 66 M; every other setting as
# main's params.yaml, so each is the stage's run with that budget up to the checkpoint's own draw).
# The three side by side on 1 torch thread each, in a clone of main; then each teacher is scored on
# the evaluation forests (evaluate@v's seed) and on fresh forests (seeds 1001, 1002); then the students
# (DAgger from each short teacher, 3 and 5 m/s side by side, 7 m/s alone on 2 threads), scored the same way.
# Usage: bash reports/exploration/short_budget/run.sh [clone folder]
set -euo pipefail
main=$(cd "$(dirname "$0")/../../.." && pwd)
here=reports/exploration/short_budget
clone=${1:-/tmp/short_budget}
git clone -q "$main" "$clone"
cd "$clone"
export PYTHONPATH="$clone/src"
for v in 3 5 7; do  # the checkpoints of commit 8cf28c5: 32 / 32 / 46 M decisions
  mkdir -p ".checkpoints/teacher_${v}ms"
  for f in model.zip state.json vecnormalize.pkl; do
    git show "8cf28c5:reports/exploration/ppo_epochs/retraining/checkpoints/teacher_${v}ms/$f" \
      > ".checkpoints/teacher_${v}ms/$f"
  done
done
tag() { [ "$1" = 7 ] && echo 66M || echo 52M; }  # the budget of speed $1
budget() { sed -e 's/^threads: 2 /threads: 1 /' -e "s/^  total_timesteps: 100000000 /  total_timesteps: $1 /" params.yaml; }
budget 52000000 > params-52M.yaml
budget 66000000 > params-66M.yaml
for v in 3 5 7; do
  replicate --params "params-$(tag "$v").yaml" teacher --speed "$v" > "teacher_$v.log" 2>&1 &
done
wait
# Score policy $1 (teacher or student) at speed $2: the evaluation forests, then fresh ones.
score() {
  bash "$main/reports/exploration/evaluate_fresh.sh" "data/models/$1_$2ms" "$2" "$main/$here/scores/$1_$2ms_$(tag "$2")"
}
for v in 3 5 7; do
  score teacher "$v"
  cp "reports/training/teacher_${v}ms.json" "$main/$here/scores/record_teacher_${v}ms_$(tag "$v").json"
done
# Students: DAgger from each short teacher and the shipped pre-trained student.
for v in 3 5; do
  replicate --params "params-$(tag "$v").yaml" dagger --speed "$v" > "dagger_$v.log" 2>&1 &
done
wait
sed 's/^threads: 1 /threads: 2 /' params-66M.yaml > params-66M-2threads.yaml
replicate --params params-66M-2threads.yaml dagger --speed 7 > dagger_7.log 2>&1
for v in 3 5 7; do
  score student "$v"
  m=$(tag "$v")
  cp "reports/training/dagger_${v}ms.json" "$main/$here/scores/record_dagger_${v}ms_$m.json"
  cp "reports/curves/dagger_${v}ms.csv" "$main/$here/scores/curve_dagger_${v}ms_$m.csv"
done
