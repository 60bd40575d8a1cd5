seed: 0
beta: 0.99
speeds:
- 3
- 5
- 7
threads: 1
forests:
  n_train: 100
  n_validation: 20
  n_evaluation: 100
  train_length: 80
  eval_length: 45
  density: 0.04
teacher:
  total_timesteps: 20000000
  n_envs: 50
  n_steps: 500
  batch_size: 12500
  n_epochs: 5
  learning_rate: 0.0003
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  net_arch:
  - 512
  - 512
  checkpoint_every: 5
  log_std_init: -1.0
  curriculum: 0.5
  curriculum_start: 0.0
  reward_clip: 1000.0
student_pretrain:
  max_timesteps: 1000000
  n_envs: 50
  n_steps: 100
  batch_size: 5000
  n_epochs: 5
  learning_rate: 0.0003
  net_arch:
  - 2048
  - 2048
  value_arch:
  - 512
  - 512
  forward_fraction: 0.8
  checkpoint_every: 5
dagger:
  iterations: 300
  n_envs: 1
  horizon: 250
  gradient_steps: 20
  batch_size: 512
  learning_rate: 0.0001
  validate_every: 10
  validation_episodes: 10
evaluate:
  episodes: 100
  trajectories: 5
