#!/usr/bin/env bash
# After the chain: student pre-training and DAgger at 7, then 3 m/s, alone on 2 threads, each by
# `dvc repro --single-item --force`, in the chain's clone DIR (whose 3 and 7 m/s teachers are the
# shipped ones); appends each stage's wall time to DIR/others.log. The students were then scored
# on the evaluation forests with `replicate evaluate ... --seed 0 --threads 1` (student_<v>ms.json).
# Usage: bash reports/exploration/hardware/chain_5ms_session46/students_3_7ms/run_others.sh DIR
set -euo pipefail
cd "$1"
export PATH="$PWD/.venv/bin:$PATH"
log=others.log
echo "# $(git log --oneline -1 | cut -c1-7), $(nproc) cores, $(grep "^threads:" params.yaml | cut -d"#" -f1), from the shipped teachers" >> $log
for v in 7 3; do
  for stage in student_pretrain dagger; do
    start=$(date +%s)
    echo "start $stage@$v $start" >> $log
    dvc repro --single-item --force "$stage@$v" > "dvc_${stage}_$v.out" 2>&1
    echo "done $stage@$v $(( $(date +%s) - start )) s" >> $log
  done
done
