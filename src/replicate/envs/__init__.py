"""RL interfaces over the swarm world: an SB3 VecEnv and a PettingZoo ParallelEnv."""
