import sys, numpy as np, torch
from checkpoint import load
from replicate.world.swarm import Outcome
ck = sys.argv[1]; frac=float(sys.argv[2]); det = sys.argv[3]=="det"
venv, model, w = load(ck, frac, control_steps=1)
obs = venv.reset()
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
