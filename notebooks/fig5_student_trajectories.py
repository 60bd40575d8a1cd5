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
# # Fig. 5: the vision-based student's swarm at 3, 5 and 7 m/s
# One evaluation forest per speed (never seen in training), top view and 3-D, each path
# coloured by v_x. Circles mark drones that reached the goal, crosses drones that failed.

# %%
import matplotlib.pyplot as plt
import yaml

from replicate.paths import trajectory_file
from replicate.plotting import (draw_forest, draw_paths, flown, load_trajectories, repo_root, save,
                                speeds_with)

speeds = speeds_with(trajectory_file, "student")
length = yaml.safe_load((repo_root() / "params.yaml").read_text())["forests"]["eval_length"]

# %%
fig = plt.figure(figsize=(14, 4.2 * len(speeds)))
for row, speed in enumerate(speeds):
    traj = load_trajectories("student", speed)
    episode = row % len(traj["centers"])  # a different forest per speed
    top = fig.add_subplot(len(speeds), 2, 2 * row + 1)
    draw_forest(top, traj["centers"][episode], traj["radii"][episode], length)
    lines = draw_paths(top, traj, episode, vmax=max(speeds) * 1.5)
    top.set_title(f"{'ABC'[row] if row < 3 else row}: student, target v_x = {speed:g} m/s")
    ax = fig.add_subplot(len(speeds), 2, 2 * row + 2, projection="3d")
    for drone in range(traj["position"].shape[2]):
        p = traj["position"][flown(traj, episode, drone), episode, drone]
        ax.scatter(p[:, 0], p[:, 1], p[:, 2], c=traj["vx"][flown(traj, episode, drone), episode,
                                                           drone], s=1, vmin=0,
                   vmax=max(speeds) * 1.5)
    ax.set_xlim(0, length), ax.set_ylim(-10, 10), ax.set_zlim(0, 12)
    ax.set_xlabel("x [m]"), ax.set_ylabel("y [m]"), ax.set_zlabel("z [m]")
    if lines is not None:
        fig.colorbar(lines, ax=top, label="v_x [m/s]", shrink=0.8)
print(save(fig, "fig5_student_trajectories"))
