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
# # Fig. 6: the teacher's avoidance at 7 m/s
# Top view and side view (x–z) of the state-based teacher's swarm in one evaluation forest:
# the paper observes the drones spreading over cruising altitudes to avoid each other.

# %%
import matplotlib.pyplot as plt
import yaml

from replicate.paths import trajectory_file
from replicate.plotting import draw_forest, draw_paths, load_trajectories, repo_root, save, speeds_with

params = yaml.safe_load((repo_root() / "params.yaml").read_text())
speed = max(speeds_with(trajectory_file, "teacher"))  # the paper's: 7 m/s
length = params["forests"]["eval_length"]
traj = load_trajectories("teacher", speed)

# %%
fig, (top, side) = plt.subplots(2, 1, figsize=(12, 8), layout="constrained")
draw_forest(top, traj["centers"][0], traj["radii"][0], length)
lines = draw_paths(top, traj, 0, vmax=speed * 1.5)
top.set_title(f"teacher, target v_x = {speed:g} m/s: top view")
draw_paths(side, traj, 0, axes=(0, 2), vmax=speed * 1.5)
side.set_xlim(0, length), side.set_ylim(0, 12)
side.axhspan(2, 8, color="tab:blue", alpha=0.06, label="rewarded 2–8 m band")
side.set_xlabel("x [m]"), side.set_ylabel("z [m]"), side.legend(loc="upper right")
side.set_title("side view: cruising altitudes")
if lines is not None:
    fig.colorbar(lines, ax=[top, side], label="v_x [m/s]", shrink=0.8)
print(save(fig, "fig6_teacher_avoidance"))
