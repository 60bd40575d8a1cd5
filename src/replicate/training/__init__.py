"""Training: the teacher (PPO), the student (PPO pre-training, then DAgger, Alg. 1)."""
