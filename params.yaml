# The full configuration: the paper's values where it gives them (Table I, Sec. II-III).
seed: 0
beta: 0.99          # DAgger mixing, Alg. 1 line 6 (top level: `dvc exp run -S beta=0.95`)
speeds: [3, 5, 7]   # target v_x, m/s
threads: 2          # torch threads
control_steps: 5    # each policy action is held 5 x dt = 0.1 s (our deviation: a 10 Hz policy)

forests:
  n_train: 100       # Sec. II-B
  n_validation: 100  # DAgger picks its student on these (README)
  n_evaluation: 100  # Sec. III: 100 experiments
  train_length: 80
  eval_length: 45
  density: 0.04      # pinned (the paper is silent)

teacher:             # Table I where it works; the deviations are measured in the README
  total_timesteps: 100000000  # policy decisions (each held 5 x dt); wall times in the README
  n_envs: 50
  n_steps: 100       # Table I: 500; shorter rollouts give 5x more updates per sample budget
  batch_size: 6250   # Table I: 50,000
  n_epochs: 3        # 5 was 1.5x slower for no gain (README)
  learning_rate: 0.0003
  learning_rate_start: 0.001                # Adam's step falls from 1e-3 to 3e-4...
  learning_rate_settle_timesteps: 10000000  # ...while the forests densify (README)
  learning_rate_decay_timesteps: 20000000  # the last 20 M decisions anneal it linearly to 0
  gamma: 0.99        # Table I, per dt = 0.02 s: a 2 s horizon (0.99^5 per 5-dt decision)
  gae_lambda: 0.95   # Table I, per dt (0.95^5 = 0.774 per decision)
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  net_arch: [256, 256]   # Table I: [512, 512]; a third of the update's cost (README)
  log_std_init: -1.5     # SB3: 0, i.e. +-15 m/s^2 white noise at the start
  log_std_fixed: true    # Table I: learned (reports/exploration/fixed_std/)
  curriculum_timesteps: 10000000  # forests densify over the first 10 M decisions...
  curriculum_start: 0.1           # ...from 10 % of their cylinders
  reward_clip: 1000.0    # SB3: 10, which clips -1000 and -450 alike
  restart_together_share: 0.5  # half the swarms restart as a whole once a drone ends (README)
  checkpoint_every: 5

student_pretrain:
  max_timesteps: 250000    # Sec. III: about 1 M; 250 k here to fit 2 h per speed (README)
  n_envs: 50
  n_steps: 100
  batch_size: 5000
  n_epochs: 5
  learning_rate: 0.0003
  net_arch: [2048, 2048]   # Sec. II-C
  value_arch: [512, 512]
  log_std_init: -1.5       # as the teacher's
  forward_fraction: 0.8
  checkpoint_every: 5

dagger:
  iterations: 300          # 300 x 5 drones x 250 steps = 375,000 interactions (Sec. III)
  n_envs: 1
  horizon: 250             # T
  gradient_steps: 20       # bounded: 20 x 512 samples per iteration, an iteration takes about 2 s on 2 cores
  batch_size: 512
  learning_rate: 0.0001
  validate_every: 10
  validation_episodes: 100  # one swarm in each validation forest: 500 drones a score

evaluate:
  episodes: 100
  trajectories: 5

density:              # issue: success against forest density, shipped policies, no retraining
  values: [0.02, 0.03, 0.04, 0.05, 0.06]
  episodes: 100
