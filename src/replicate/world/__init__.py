"""The simulated world of Sec. II: forests, point-mass dynamics, depth camera, reward, swarm."""
