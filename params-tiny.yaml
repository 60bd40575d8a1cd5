# The tiny configuration CI runs through the whole dvc.yaml (`replicate smoke`).
# Same world, same stages; only budgets and network sizes shrink.
seed: 0
beta: 0.99
speeds: [3, 5, 7]
threads: 1
control_steps: 5

forests:
  n_train: 4
  n_validation: 2
  n_evaluation: 2
  train_length: 80
  eval_length: 45
  density: 0.04

teacher:
  total_timesteps: 2000
  n_envs: 2
  n_steps: 100
  batch_size: 500
  n_epochs: 1
  learning_rate: 0.0003
  learning_rate_start: 0.001
  learning_rate_settle_timesteps: 1000
  learning_rate_decay_timesteps: 500
  restart_together_share: 0.5   # one of the two swarms restarts whole
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  net_arch: [32, 32]
  checkpoint_every: 1

student_pretrain:
  max_timesteps: 1000
  n_envs: 1
  n_steps: 100
  batch_size: 250
  n_epochs: 1
  learning_rate: 0.0003
  net_arch: [64, 64]
  value_arch: [32]
  forward_fraction: 0.8
  checkpoint_every: 1

dagger:
  iterations: 3
  n_envs: 1
  horizon: 20
  gradient_steps: 5
  batch_size: 64
  learning_rate: 0.0001
  validate_every: 2
  validation_episodes: 1

evaluate:
  episodes: 2
  trajectories: 2

density:              # issue: success against forest density, shipped policies, no retraining
  values: [0.02, 0.06]
  episodes: 1
