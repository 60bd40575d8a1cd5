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
# # Training curves
# Teacher success rate (share of drone episodes that end at the goal) and mean v_x against
# interactions, the student's pre-training v_x, and DAgger's validation success rate.

# %%
import matplotlib.pyplot as plt
import pandas as pd

from replicate.paths import curve_file
from replicate.plotting import repo_root, save, speeds_with

root = repo_root()
speeds = speeds_with(curve_file, "teacher")
curve = lambda stage, v: pd.read_csv(root / curve_file(stage, v))

# %%
fig, axes = plt.subplots(2, 2, figsize=(12, 8))
for v in speeds:
    teacher = curve("teacher", v)
    # One rollout's ended episodes swing with the swarms' shared time limit, so pool 20 of them.
    pooled = ((teacher["success_rate"] * teacher["episodes"]).rolling(20, min_periods=1).sum()
              / teacher["episodes"].rolling(20, min_periods=1).sum())
    axes[0, 0].plot(teacher["interactions"], pooled, label=f"{v:g} m/s")
    axes[0, 0].plot(teacher["interactions"], teacher["density_fraction"], ":", color="0.5",
                    label="share of cylinders (curriculum)" if v == speeds[0] else None)
    axes[0, 1].plot(teacher["interactions"], teacher["mean_vx"], label=f"{v:g} m/s")
    if not (root / "reports" / "curves" / f"dagger_{v:g}ms.csv").exists():
        continue
    pre = curve("student_pretrain", v)
    axes[1, 0].plot(pre["interactions"], pre["mean_vx"], label=f"{v:g} m/s")
    dagger = curve("dagger", v).dropna(subset=["validation_success_rate"])
    axes[1, 1].plot(dagger["interactions"], dagger["validation_success_rate"], "o-",
                    label=f"{v:g} m/s")
titles = [("teacher: success rate (training episodes, 20 rollouts pooled)", "success rate"), ("teacher: mean v_x", "v_x [m/s]"),
          ("student pre-training: mean v_x", "v_x [m/s]"),
          ("DAgger: validation success rate", "success rate")]
for ax, (title, ylabel) in zip(axes.flat, titles):
    ax.set_title(title), ax.set_xlabel("interactions"), ax.set_ylabel(ylabel), ax.legend()
fig.tight_layout()
print(save(fig, "training_curves"))
