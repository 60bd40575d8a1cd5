import sys, numpy as np, torch
from checkpoint import load
ck = sys.argv[1]; frac=float(sys.argv[2])
venv, model, w = load(ck, frac, control_steps=5)
obs = venv.reset()
rows=[]; ends={}
for t in range(600):
    raw = venv.get_original_obs()
    act,_ = model.predict(obs, deterministic=True)
    val = model.policy.predict_values(torch.as_tensor(obs)).detach().numpy().ravel()
    o = raw.reshape(-1, raw.shape[-1])
    rel = o[:, 12:30].reshape(-1, 6, 3)
    # the nearest cylinder ahead whose axis is within r + 0.25 + 0.5 of the drone's line
    for k in range(len(o)):
        for j in range(6):
            dx, dy, r = rel[k, j]
            if 0 < dx < 6 and abs(dy) < r + 0.75 and r > 0:
                rows.append((dx, dy, r, act[k, 1], act[k, 0], o[k, 4], val[k])); break
    obs, rew, done, infos = venv.step(act)
    for i in np.flatnonzero(done):
        ends[infos[i]["outcome"]] = ends.get(infos[i]["outcome"], 0) + 1
rows = np.array(rows)
dx, dy, r, ay, ax, vy, v = rows.T
print("ends", ends, "samples", len(rows))
for lo, hi in [(0, 1.5), (1.5, 3), (3, 6)]:
    m = (dx >= lo) & (dx < hi)
    print(f"dx {lo}-{hi}: n={m.sum()} corr(a_y, dy)={np.corrcoef(ay[m], dy[m])[0,1]:.2f} "
          f"mean|a_y|={np.abs(ay[m]).mean():.2f} mean a_x={ax[m].mean():.2f} corr(v_y,dy)={np.corrcoef(vy[m], dy[m])[0,1]:.2f} value={v[m].mean():.2f}")
m = dx > 6
