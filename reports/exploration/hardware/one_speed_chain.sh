#!/usr/bin/env bash
# Time one speed's whole chain (teacher, student pre-training, DAgger, evaluation, density), retrained
# from scratch as `dvc repro` would, on 2 threads, in its own clone of main with its own venv.
# Resumable: run the same command again after an interruption; the teacher resumes from its
# checkpoints, finished stages are skipped, and every segment's wall time is appended to the log.
# SEED (optional) replaces params.yaml's top-level seed in the clone: another draw of the same
# training on the same forests (the forests stage does not rerun).
# SAVED (optional) carries the teacher's checkpoint and the chain's log across sessions: a new DIR
# starts from SAVED when it holds them, and with `save` the running teacher is paused while they are
# copied into SAVED, then resumed (commit SAVED before the session ends).
# STAGES (optional, environment) runs only those stages, in that order, e.g. "student_pretrain dagger"
# in an existing DIR whose teacher is kept.
# Usage: bash reports/exploration/hardware/one_speed_chain.sh SPEED DIR [SEED [SAVED [save]]]
#   (DIR under main's ignored .checkpoints/ survives between sessions)
set -euo pipefail
v=$1
dir=$2
seed=${3:-}
saved=${4:-}
main=$(cd "$(dirname "$0")/../../.." && pwd)
log="chain_${v}ms.log"
checkpoint=".checkpoints/teacher_${v}ms"
files="model.zip state.json vecnormalize.pkl"
if [ "${5:-}" = save ]; then
  pids=$(pgrep -f "$dir/.venv/bin/replicate teacher --speed $v" || true)  # this DIR's teacher only
  [ -n "$pids" ] && kill -STOP $pids
  mkdir -p "$saved"
  for f in $files; do cp "$dir/$checkpoint/$f" "$saved/"; done
  cp "$dir/$log" "$saved/"
  [ -n "$pids" ] && kill -CONT $pids
  exit 0
fi
if [ ! -d "$dir/.git" ]; then
  git clone -q "$main" "$dir"
  if [ -n "$seed" ]; then
    sed -i "s/^seed: [0-9]*$/seed: $seed/" "$dir/params.yaml"
    grep -q "^seed: $seed$" "$dir/params.yaml"
  fi
  (cd "$dir" && bash setup.sh > setup.log 2>&1)
  if [ -n "$saved" ] && [ -f "$saved/state.json" ]; then
    mkdir -p "$dir/$checkpoint"
    for f in $files; do cp "$saved/$f" "$dir/$checkpoint/"; done
    cp "$saved/$log" "$dir/"
    echo "resumed in a new clone from $saved" >> "$dir/$log"
  fi
fi
cd "$dir"
export PATH="$dir/.venv/bin:$PATH"
echo "# $(git log --oneline -1 | cut -c1-7), $(nproc) cores, $(grep "^threads:" params.yaml | cut -d"#" -f1), $(grep "^seed:" params.yaml)" >> "$log"
for stage in ${STAGES:-teacher student_pretrain dagger evaluate density}; do
  if grep -q "^done $stage@$v" "$log"; then continue; fi
  start=$(date +%s)
  echo "start $stage@$v $start" >> "$log"
  dvc repro --single-item --force "$stage@$v" > "dvc_${stage}_$v.out" 2>&1
  echo "done $stage@$v $(( $(date +%s) - start )) s" >> "$log"
done
echo "finished; stage records in reports/training/, scores in reports/eval/ and reports/density/" >> "$log"
