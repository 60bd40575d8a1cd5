# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Fig. 3: a training forest with the swarm
# One of the 100 training configurations (80 × 20 × 12 m), with the five drones on the start
# line, as the `forests` stage wrote it.

# %%
import matplotlib.pyplot as plt
import numpy as np

from replicate import Forests, SwarmWorld, WorldConfig
from replicate.paths import forests_file
from replicate.plotting import draw_forest, repo_root, save

forests = Forests.load(repo_root() / forests_file("train"))
config = WorldConfig(length=forests.length)
world = SwarmWorld(config, forests, 1, seed=0)  # draws a configuration and jitters it

# %%
fig = plt.figure(figsize=(12, 9))
grid = fig.add_gridspec(2, 1, height_ratios=[1, 1.6])
top = fig.add_subplot(grid[0])
draw_forest(top, world.centers[0], world.radii[0], config.length)
top.scatter(world.position[0, :, 0], world.position[0, :, 1], c="tab:red", s=25, zorder=3,
            label="drones")
top.legend(loc="upper right")
top.set_title(f"Training forest {world.forest_index[0]} (top view)")

ax = fig.add_subplot(grid[1], projection="3d")
theta = np.linspace(0, 2 * np.pi, 24)
for (x, y), r in zip(world.centers[0], world.radii[0]):
    xs, ys = x + r * np.cos(theta), y + r * np.sin(theta)
    ax.plot_surface(np.stack([xs, xs]), np.stack([ys, ys]),
                    np.stack([np.zeros_like(xs), np.full_like(xs, config.cylinder_height)]),
                    color="0.5", alpha=0.5, linewidth=0)
ax.scatter(*world.position[0].T, c="tab:red", s=40, depthshade=False, zorder=10)
ax.set_xlim(0, config.length), ax.set_ylim(-config.width / 2, config.width / 2)
ax.set_zlim(0, config.height)
ax.set_box_aspect((config.length, config.width, config.height), zoom=1.6)
ax.set_xlabel("x [m]"), ax.set_ylabel("y [m]"), ax.set_zlabel("z [m]")
ax.view_init(elev=25, azim=-70)
print(save(fig, "fig3_training_forest"))
