"""Collect (flat obs, oracle_joint labels, oracle_whole labels, terrain) with the joint oracle + per-joint noise."""
import sys, numpy as np, torch
torch.set_num_threads(1)
from cobra_local_nav.learning.rollout import make_env, flatten_obs
from cobra_local_nav.learning.oracle import PatchOracle
from cobra_local_nav.library import LIBRARY_WAVE_T3
out, steps, lo, hi, seed = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5])
lib = list(LIBRARY_WAVE_T3)
env = make_env({"id": "CobraAdaptive-v0", "kwargs": {"library": lib, "terrain": ["P1","P2","P3","P4","P5","P6"],
               "terrain_seeds": (lo, hi), "episode_time": 30.0}})
gaits = env.get_wrapper_attr("library")
oj, ow = PatchOracle(gaits, "joint"), PatchOracle(gaits, "whole")
rng = np.random.default_rng(seed)
O, J, W, T, A = [], [], [], [], []
obs, _ = env.reset(seed=int(rng.integers(2**31)))
rets, R = [], 0.0
for t in range(steps):
    lj, lw = oj(env, obs), ow(env, obs)
    a = lj.copy(); sw = rng.random(len(a)) < 0.1; a[sw] = rng.integers(0, len(lib), sw.sum())
    O.append(flatten_obs(env.observation_space, obs)); J.append(lj); W.append(lw[0]); T.append(env.unwrapped.terrain); A.append(a)
    obs, r, term, trunc, info = env.step(a); R += r
    if term or trunc:
        rets.append(R); R = 0.0
        obs, _ = env.reset(seed=int(rng.integers(2**31)))
    if t % 1000 == 0: print(t, len(rets), np.mean(rets) if rets else None, flush=True)
np.savez_compressed(out, obs=np.asarray(O, np.float32), joint=np.asarray(J), whole=np.asarray(W), terrain=np.asarray(T), act=np.asarray(A))
print("saved", out, len(O), "returns", np.mean(rets))
