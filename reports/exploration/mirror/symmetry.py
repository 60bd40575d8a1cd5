"""How mirror-symmetric is a teacher? The gap |mu(M o) - M mu(o)| between its mean action at the
mirrored state and the mirrored mean action, over 200 decisions of 10 swarms flying the 5 m/s
training forests with its own mean actions, and the share of states where the gap puts M mu(o)
outside the policy's 99.9 % ellipsoid at M o. FOLDER is a shipped policy folder (policy.pt) or
an SB3 checkpoint (model.zip, vecnormalize.pkl). Needs mirror_share.patch's src:

    PYTHONPATH=CLONE/src python reports/exploration/mirror/symmetry.py FOLDER   # from CLONE
"""
import sys, pickle, numpy as np, torch
from pathlib import Path
torch.set_num_threads(1)
from replicate.world.config import WorldConfig
from replicate.world.forest import Forests
from replicate.world.swarm import SwarmWorld, mirror_teacher_observation
from replicate.training.mirror import ACTION_SIGNS
folder = Path(sys.argv[1]); speed = float(sys.argv[2]) if len(sys.argv) > 2 else 5.0
f = np.load("data/forests/train.npz")
forests = Forests(f["centers"], f["radii"], float(f["length"]))
cfg = WorldConfig(speed=speed, length=forests.length)
if (folder / "policy.pt").exists():
    from replicate.policies import load_policy
    p = load_policy(folder)
    def mu(raw):
        with torch.no_grad():
            return p.net(torch.as_tensor(p.normalization(raw))).numpy()
    sigma = np.exp(-1.5)
else:
    from stable_baselines3 import PPO
    model = PPO.load(folder / "model.zip", device="cpu")
    vn = pickle.load(open(folder / "vecnormalize.pkl", "rb"))
    def mu(raw):
        o = np.clip((raw - vn.obs_rms.mean) / np.sqrt(vn.obs_rms.var + vn.epsilon), -10, 10).astype(np.float32)
        with torch.no_grad():
            return model.policy.get_distribution(torch.as_tensor(o)).distribution.mean.numpy()
    sigma = np.exp(model.policy.log_std.detach().numpy())
world = SwarmWorld(cfg, forests, 10, seed=0)
gaps = []
for t in range(200):
    raw = world.teacher_observation().reshape(-1, 42)
    m = mu(raw)
    gaps.append(np.abs(m * ACTION_SIGNS - mu(mirror_teacher_observation(raw, cfg))))
    r = world.step(np.clip(m, -1, 1).reshape(10, 5, 3))
    world.restart(r.terminated | r.truncated)
g = np.concatenate(gaps)
z2 = ((g / sigma) ** 2).sum(-1)
print(folder, "mean |gap| x/y/z", g.mean(0).round(3), "share z2 > 16.27:", (z2 > 16.27).mean().round(3))
