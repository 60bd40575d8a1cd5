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
# # Fig. 4: a depth image and its min-pooled features
# The 160 × 120 depth image of the middle drone a few metres into a training forest, and the
# 16 × 12 min-pooled image that the student sees (Sec. II-C).

# %%
import matplotlib.pyplot as plt
import numpy as np

from replicate import Forests, depth_features, minpool_depth, render_depth
from replicate.paths import forests_file
from replicate.plotting import repo_root, save

forests = Forests.load(repo_root() / forests_file("train"))
centers, radii = forests.centers[0], forests.radii[0]
yaw = 0.0


def clearance(p):
    return np.min(np.hypot(*(centers - p[:2]).T) - radii)


# A viewpoint along the centre line, at least 2 m from every cylinder, that sees the most of them.
candidates = [np.array([x, 0.0, 4.0]) for x in np.arange(1.0, 40.0, 0.5)]
candidates = [p for p in candidates if clearance(p) >= 2.0]
position = max(candidates, key=lambda p: np.mean(render_depth(p, yaw, centers, radii) < 9.9))
depth = render_depth(position, yaw, centers, radii)
pooled = minpool_depth(depth)
assert np.allclose(pooled, depth_features(position[None], [yaw], centers, radii)[0], atol=1e-4)

# %%
fig, axes = plt.subplots(1, 2, figsize=(11, 3.8))
for ax, image, title in [(axes[0], depth, "depth image, 160 × 120"),
                         (axes[1], pooled, "min-pooled, 16 × 12")]:
    im = ax.imshow(image, cmap="magma", vmin=0, vmax=10)
    ax.set_title(title)
    ax.set_xticks([]), ax.set_yticks([])
fig.colorbar(im, ax=axes, label="z-depth [m]", shrink=0.9)
fig.suptitle(f"camera at x = {position[0]:g} m, y = 0, z = {position[2]:g} m, looking along +x")
print(save(fig, "fig4_depth_minpool"))
