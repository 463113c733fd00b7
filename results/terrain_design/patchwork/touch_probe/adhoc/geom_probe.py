"""Does contact geometry (taxel positions, as /tactile carries them) tell the ground? drive=library."""
import sys, numpy as np, torch
torch.set_num_threads(1)
from cobra_local_nav.learning.rollout import make_env, flatten_obs
from cobra_local_nav.learning.oracle import kinds_at_joints
from cobra_local_nav.networks import joint_taxels
from cobra_local_nav.library import LIBRARY_WAVE_T3
from cobra_bringup.evaluation.touch_probe import fit_probe, joint_features
terrains = sys.argv[1].split(","); steps, vsteps = int(sys.argv[2]), int(sys.argv[3])
def collect(n, seeds, seed):
    env = make_env({"id": "CobraAdaptive-v0", "kwargs": {"library": list(LIBRARY_WAVE_T3), "terrain": terrains, "terrain_seeds": seeds, "episode_time": 30.0}})
    b = env.unwrapped; rng = np.random.default_rng(seed); O, P, F, K = [], [], [], []
    obs, _ = env.reset(seed=int(rng.integers(2**31))); held = 0
    for t in range(n):
        if held == 0: g, held = int(rng.integers(6)), 10
        held -= 1
        a = np.full(11, g); sw = rng.random(11) < 0.1; a[sw] = rng.integers(0, 6, sw.sum())
        O.append(flatten_obs(env.observation_space, obs)); P.append(b.sim.taxel_positions()); F.append(b.sim.tactile()); K.append(kinds_at_joints(b))
        obs, r, te, tr, _ = env.step(a)
        if te or tr: obs, _ = env.reset(seed=int(rng.integers(2**31))); held = 0
    return np.array(O, np.float32), np.array(P), np.array(F), np.array(K), b.sim.layout.link
Ot, Pt, Ft, Kt, link = collect(steps, (0, 9999), 0)
Ov, Pv, Fv, Kv, _ = collect(vsteps, (100000, 100039), 1)
groups = joint_taxels(link, 11); gi = np.where(groups < 0, 0, groups)
def geom(P, F):
    loc = P[:, gi]                                   # (N, K, W, 3)
    rel = loc - loc.mean(2, keepdims=True)
    f = np.log1p(np.clip(F[:, gi], 0, None))[..., None]
    c = (F[:, gi] > 0.01)[..., None].astype(float)
    # contact-weighted slope of z along the joint's horizontal principal direction
    feats = np.concatenate([rel, f, c, rel[..., 2:3] * c], -1).reshape(len(P), 11, -1)
    return feats
eye = np.eye(11)
def X(feats): return np.concatenate([feats, np.broadcast_to(eye, (len(feats), 11, 11))], -1).reshape(len(feats) * 11, -1)
kinds = sorted(set(Kt.ravel()) | set(Kv.ravel())); code = {k: i for i, k in enumerate(kinds)}
yt = np.vectorize(code.get)(Kt).ravel(); yv = np.vectorize(code.get)(Kv).ravel()
desc = np.array([k in ("T3", "T5") for k in kinds]); dt, dv = desc[yt].astype(int), desc[yv].astype(int)
force_t, force_v = joint_features(Ot, groups, 10, 207), joint_features(Ov, groups, 10, 207)
for name, (a, b) in {"force history": (force_t, force_v), "contact geometry now": (geom(Pt, Ft), geom(Pv, Fv)),
                     "both": (np.concatenate([force_t, geom(Pt, Ft)], -1), np.concatenate([force_v, geom(Pv, Fv)], -1))}.items():
    for tname, (ytr, yva) in (("kind", (yt, yv)), ("descent", (dt, dv))):
        r = fit_probe(X(a), ytr, X(b), yva, epochs=15)
        print(name, tname, f"{r['accuracy']:.3f} (majority {r['majority']:.3f})", flush=True)
