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
# # Fig. 7: teacher and student in the same forest at 3 m/s
# The evaluate stage flies both policies in the same evaluation forests with the same jitter,
# so episode 0 of each is the same forest and the same start.

# %%
import matplotlib.pyplot as plt
import numpy as np
import yaml

from replicate.paths import trajectory_file
from replicate.plotting import draw_forest, draw_paths, load_trajectories, repo_root, save, speeds_with

params = yaml.safe_load((repo_root() / "params.yaml").read_text())
speed = min(speeds_with(trajectory_file, "student"))  # the paper's: 3 m/s
length = params["forests"]["eval_length"]
teacher, student = load_trajectories("teacher", speed), load_trajectories("student", speed)
assert np.allclose(teacher["centers"][0], student["centers"][0])  # the same forest

# %%
fig, axes = plt.subplots(2, 1, figsize=(12, 8), sharex=True)
for ax, traj, name in [(axes[0], teacher, "state-based teacher"),
                       (axes[1], student, "vision-based student")]:
    draw_forest(ax, traj["centers"][0], traj["radii"][0], length)
    lines = draw_paths(ax, traj, 0, vmax=speed * 2)
    ax.set_title(f"{name}, target v_x = {speed:g} m/s")
if lines is not None:
    fig.colorbar(lines, ax=axes, label="v_x [m/s]", shrink=0.8)
print(save(fig, "fig7_teacher_vs_student"))
