#!/usr/bin/env bash
# Teachers with [128, 128] MLPs (policy and value) instead of the shipped [256, 256], everything
# else as main's params.yaml (100 M decisions, 3 epochs, the settling and annealed step size, the
# mixed world): the teacher@v stage's own command, three side by side on 1 torch thread each, in a
# clone under .checkpoints/ (ignored by git and DVC, so a stopped session can resume it: run this
# again with the same folder). watch.sh copies and scores the checkpoints at 20, 40, 50, 65, 80 M;
# score.sh scores the final policies.
# Usage: bash reports/exploration/net_width_128/run.sh [clone folder]
set -euo pipefail
main=$(cd "$(dirname "$0")/../../.." && pwd)
here=reports/exploration/net_width_128
clone=${1:-$main/.checkpoints/width128}
[ -d "$clone" ] || git clone -q "$main" "$clone"
cd "$clone"
export PYTHONPATH="$clone/src" PATH="$main/.venv/bin:$PATH"
sed -e 's/^threads: 2 /threads: 1 /' -e 's/^  net_arch: \[256, 256\] /  net_arch: [128, 128] /' \
  params.yaml > params-w128.yaml
for v in 3 5 7; do  # resumes from .checkpoints/teacher_<v>ms when it exists
  nohup replicate --params params-w128.yaml teacher --speed "$v" >> "teacher_$v.log" 2>&1 &
done
nohup bash "$main/$here/watch.sh" "$main/$here/scores" >> watch.log 2>&1 &
for v in 3 5 7; do  # waits for teacher@v's final policy, then scores it
  nohup bash "$main/$here/score.sh" "$v" "$main/$here/scores" >> "score_$v.log" 2>&1 &
done
wait
