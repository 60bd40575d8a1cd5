#!/usr/bin/env bash
# Carries out condition 2 of README.md's rule (met in session 68) on a clean checkout of main:
# keeps the shipped scores in shipped_beta_099/, applies ../mirror/narrow_noise/by_speed.patch
# (the 5 m/s teacher's own actor and noise) and beta 0.95, puts the mirror -1.0 seed-0 5 m/s teacher
# and the three beta 0.95 students in data/models/ with their records, curves and fresh-forest
# scores, records the stages they came from with `dvc commit`, and reruns what depends on them
# (`dvc repro`: evaluation, density, Table II, figures).
# Usage: bash reports/exploration/beta_095/adopt.sh [ROOT]   (ROOT: a clone of main; default main)
set -euo pipefail
root=${1:-$(cd "$(dirname "$0")/../../.." && pwd)}
cd "$root"
# A clone without a venv of its own uses main's, with its own src/ first (as lib.sh's use_clone).
venv=$root/.venv; [ -x "$venv/bin/dvc" ] || venv=$(cd "$(dirname "$0")/../../.." && pwd)/.venv
export PATH="$venv/bin:$PATH" PYTHONPATH="$root/src"
b=reports/exploration/beta_095
nn=reports/exploration/mirror/narrow_noise
keep=$b/shipped_beta_099

mkdir -p "$keep"
cp reports/eval/*.json reports/generalization/*.json reports/table2.md "$keep/"
for f in training/teacher_5ms.json curves/teacher_5ms.csv; do cp "reports/$f" "$keep/${f//\//_}"; done
for v in 3 5 7; do
  for f in "training/dagger_${v}ms.json" "curves/dagger_${v}ms.csv"; do cp "reports/$f" "$keep/${f//\//_}"; done
done

git apply "$nn/by_speed.patch"
sed -i 's/^beta: 0.99 /beta: 0.95 /' params.yaml
grep -q '^beta: 0.95 ' params.yaml

# (policy folder, scores folder) per replaced stage output
put() {
  local policy=$1 scores=$2 name stage
  name=$(basename "$policy")
  stage=${name%%_*}; [ "$stage" = student ] && stage=dagger
  rm -rf "data/models/$name" && cp -r "$policy" data/models/
  cp "$scores/record_${stage}_${name#*_}.json" "reports/training/${stage}_${name#*_}.json"
  cp "$scores/curve_${stage}_${name#*_}.csv" "reports/curves/${stage}_${name#*_}.csv"
  cp "$scores/${name}_seed1001.json" "$scores/${name}_seed1002.json" reports/generalization/
}
put "$nn/teachers/teacher_5ms" "$nn/scores"
put "$nn/beta_095/students/student_5ms" "$nn/beta_095/scores"
put "$b/students/student_3ms" "$b/scores"
put "$b/students/student_7ms" "$b/scores"

# The patch changes src/, a dependency of every training stage; by_speed_check.txt showed the
# forests, the 3 and 7 m/s teachers and the pre-training compute the same with it.
dvc commit -f forests teacher@3 teacher@5 teacher@7 student_pretrain@3 student_pretrain@5 \
  student_pretrain@7 dagger@3 dagger@5 dagger@7
dvc repro
dvc status
# DVC rewrites git's index with the files' new stat data but their old hashes, so `git status`
# would miss some replaced files (seen in the dry run, adopt_dry_run.txt); a fresh index from HEAD
# makes git hash them again.
git read-tree HEAD
git status --short
