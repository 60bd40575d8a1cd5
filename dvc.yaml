# Every output is git-tracked (cache: false): a fresh clone holds the whole pipeline's state,
# so `dvc status` is clean and `dvc repro` retrains nothing without a DVC remote.
stages:
  forests:
    cmd: replicate forests
    deps:
      - src/replicate/world
    params:
      - seed
      - forests
    outs:
      - data/forests/train.npz:
          cache: false
      - data/forests/validation.npz:
          cache: false
      - data/forests/evaluation.npz:
          cache: false

  teacher:
    matrix:
      speed: ${speeds}
    cmd: replicate teacher --speed ${item.speed}
    deps:
      - data/forests/train.npz
      - src/replicate/world
      - src/replicate/envs
      - src/replicate/training/ppo.py
      - src/replicate/training/teacher.py
    params:
      - seed
      - control_steps
      - teacher
    outs:
      - data/models/teacher_${item.speed}ms:
          cache: false
    metrics:
      - reports/training/teacher_${item.speed}ms.json:
          cache: false
    plots:
      - reports/curves/teacher_${item.speed}ms.csv:
          cache: false
          x: interactions
          y: success_rate

  student_pretrain:
    matrix:
      speed: ${speeds}
    cmd: replicate student-pretrain --speed ${item.speed}
    deps:
      - data/forests/train.npz
      - src/replicate/world
      - src/replicate/envs
      - src/replicate/training/ppo.py
      - src/replicate/training/student.py
    params:
      - seed
      - control_steps
      - student_pretrain
    outs:
      - data/models/student_pretrain_${item.speed}ms:
          cache: false
    metrics:
      - reports/training/student_pretrain_${item.speed}ms.json:
          cache: false
    plots:
      - reports/curves/student_pretrain_${item.speed}ms.csv:
          cache: false
          x: interactions
          y: mean_vx

  dagger:
    matrix:
      speed: ${speeds}
    cmd: replicate dagger --speed ${item.speed}
    deps:
      - data/forests/train.npz
      - data/forests/validation.npz
      - data/models/teacher_${item.speed}ms
      - data/models/student_pretrain_${item.speed}ms
      - src/replicate/world
      - src/replicate/policies.py
      - src/replicate/training/dagger.py
      - src/replicate/evaluation/evaluate.py
    params:
      - seed
      - control_steps
      - beta
      - dagger
    outs:
      - data/models/student_${item.speed}ms:
          cache: false
    metrics:
      - reports/training/dagger_${item.speed}ms.json:
          cache: false
    plots:
      - reports/curves/dagger_${item.speed}ms.csv:
          cache: false
          x: iteration
          y: validation_success_rate

  evaluate:
    matrix:
      speed: ${speeds}
    cmd:
      - >-
        replicate evaluate --policy data/models/teacher_${item.speed}ms --speed ${item.speed}
        --forests data/forests/evaluation.npz --episodes ${evaluate.episodes} --seed ${seed}
        --keep ${evaluate.trajectories}
        --out reports/eval/teacher_${item.speed}ms.json
        --trajectories data/trajectories/teacher_${item.speed}ms.npz
      - >-
        replicate evaluate --policy data/models/student_${item.speed}ms --speed ${item.speed}
        --forests data/forests/evaluation.npz --episodes ${evaluate.episodes} --seed ${seed}
        --keep ${evaluate.trajectories}
        --out reports/eval/student_${item.speed}ms.json
        --trajectories data/trajectories/student_${item.speed}ms.npz
    deps:
      - data/forests/evaluation.npz
      - data/models/teacher_${item.speed}ms
      - data/models/student_${item.speed}ms
      - src/replicate/world
      - src/replicate/policies.py
      - src/replicate/evaluation/evaluate.py
    params:
      - seed
      - evaluate
    outs:
      - data/trajectories/teacher_${item.speed}ms.npz:
          cache: false
      - data/trajectories/student_${item.speed}ms.npz:
          cache: false
    metrics:
      - reports/eval/teacher_${item.speed}ms.json:
          cache: false
      - reports/eval/student_${item.speed}ms.json:
          cache: false

  density:
    matrix:
      speed: ${speeds}
    cmd: replicate density --speed ${item.speed}
    deps:
      - data/models/teacher_${item.speed}ms
      - data/models/student_${item.speed}ms
      - src/replicate/world
      - src/replicate/policies.py
      - src/replicate/evaluation/evaluate.py
    params:
      - seed
      - forests.eval_length
      - density
    metrics:
      - reports/density/${item.speed}ms.json:
          cache: false

  table2:
    cmd: replicate table2
    deps:
      - reports/eval
      - src/replicate/evaluation/table2.py
    params:
      - speeds
    outs:
      - reports/table2.md:
          cache: false
      - reports/table2.csv:
          cache: false

  figures:
    cmd: replicate figures
    deps:
      - notebooks
      - src/replicate/plotting.py
      - data/forests/train.npz
      - data/trajectories
      - reports/curves
      - reports/eval
      - reports/density
    outs:
      - reports/figures:
          cache: false
