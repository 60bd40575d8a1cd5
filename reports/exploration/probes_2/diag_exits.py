import sys, numpy as np, torch
from replicate.cli import set_threads
set_threads(1)
from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import VecNormalize, VecMonitor
from replicate.envs.vec_env import SwarmVecEnv
from replicate.world.config import WorldConfig
from replicate.world.forest import generate_forests, Stream
from replicate.world.swarm import Outcome
ck = sys.argv[1]; frac=float(sys.argv[2]); det = sys.argv[3]=="det"
cfg = WorldConfig(speed=3.0)
forests = generate_forests(cfg, 100, 0, Stream.TRAIN)
env = SwarmVecEnv(cfg, forests, 20, "teacher", seed=5)
env.world.density_fraction=frac
venv = VecNormalize.load(ck+"/vecnormalize.pkl", VecMonitor(env)); venv.training=False
model = PPO.load(ck+"/model.zip", env=venv, device="cpu")
obs = venv.reset()
w = env.world
exits = {"x<0":0,"x>L":0,"y":0,"z<0":0,"z>H":0}; other={}
vxs=[]; zs=[]
for t in range(2000):
    act,_ = model.predict(obs, deterministic=det)
    prev = w.position.copy()
    obs, r, done, infos = venv.step(act)
    for k in np.flatnonzero(done):
        o = infos[k]["outcome"]
        if o=="OUT_OF_MAP":
            e,i = divmod(k,5); p = prev[e,i]
            if p[2]<1: exits["z<0"]+=1
            elif p[2]>11: exits["z>H"]+=1
            elif p[0]<1: exits["x<0"]+=1
            elif abs(p[1])>9: exits["y"]+=1
            else: exits["x>L"]+=1
        else: other[o]=other.get(o,0)+1
    vxs.append(w.velocity[...,0].mean()); zs.append(np.abs(w.position[...,2]-5).mean())
print("exits",exits,"other",other,"vx",np.mean(vxs),"|z-5|",np.mean(zs))
