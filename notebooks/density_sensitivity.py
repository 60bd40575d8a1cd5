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
# # Success rate against forest density
# The paper does not give its forest density (we pinned 0.04 cylinders per m²). The `density`
# stage flies the shipped teacher and student, without retraining, in fresh evaluation forests
# of other densities, so that our numbers can be placed against the paper's whatever its
# density was. Bands are Wilson 95 % intervals.

# %%
import json

import matplotlib.pyplot as plt

from replicate.paths import density_file
from replicate.plotting import repo_root, save, speeds_with

root = repo_root()
speeds = speeds_with(density_file)

# %%
fig, axes = plt.subplots(1, len(speeds), figsize=(4.5 * len(speeds), 3.8), sharey=True,
                         squeeze=False)
axes = axes[0]
for ax, v in zip(axes, speeds):
    rows = json.loads((root / density_file(v)).read_text())["results"]
    for kind, colour in [("teacher", "tab:blue"), ("student", "tab:orange")]:
        r = sorted((x for x in rows if x["kind"] == kind), key=lambda x: x["density"])
        d = [x["density"] for x in r]
        ax.plot(d, [x["success_rate"] for x in r], "o-", color=colour, label=kind)
        ax.fill_between(d, [x["success_ci95"][0] for x in r], [x["success_ci95"][1] for x in r],
                        color=colour, alpha=0.2)
    ax.axvline(0.04, color="0.5", ls=":", lw=1)
    ax.set_title(f"target v_x = {v:g} m/s"), ax.set_xlabel("cylinders per m²")
    ax.set_ylim(0, 1)
axes[0].set_ylabel("success rate"), axes[0].legend()
fig.tight_layout()
print(save(fig, "success_vs_density"))
