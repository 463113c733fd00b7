"""The Q-filter diagnostic (README "Learning"; run by hand, in the venv: python results/clone_trials/
finetune_variants.py T1:scripted_sidewinding A_trainer ...): the trainer's warm start (noisy scripted
data, mse clone, critic-only updates), then online SAC fine-tuning variants, evaluated on the 20
selection episodes at 50/250/1000 updates. Output: finetune_variants.log (two processes, A-C and D-F), run at 8e24e2c: its mse clone had no
spread term yet (the actor's std stayed at its initial ~1; the deterministic evaluations do not use it)."""
import copy, sys, numpy as np, torch
torch.set_num_threads(1)
from cobra_local_nav.learning.rollout import RolloutWorker
from cobra_local_nav.learning.replay import ReplayBuffer
from cobra_local_nav.learning.sac import SAC, SACConfig
terrain, gait = sys.argv[1].split(":")
spec = {"id": "CobraCPG-v0", "kwargs": {"tactile": False, "action": "wave", "episode_time": 30.0, "terrain_seed": 0, "terrain": terrain}}
w = RolloutWorker(spec, {"kind": "gaussian", "hidden": [256, 256]}, seed=1000, warmup_noise=0.1)
buf = ReplayBuffer(21, 6, 200000, 0)
while buf.size < 3000:
    buf.add_batch(w.collect(50, gait)["batch"])
seeds = list(range(10000, 10020))
def ev(sac):
    w.set_weights({k: v.detach().clone() for k, v in sac.actor.state_dict().items()}, 0)
    return float(np.mean(w.selection_returns(seeds)))
base = SAC(21, 6, SACConfig(hidden=(256, 256), lr=3e-4, bc_loss="mse", gamma=0.95, init_alpha=0.01), seed=0)
for _ in range(2000):
    base.clone_update(buf.sample(256))
for _ in range(2000):
    base.update(buf.sample(256), actor=False)
print(f"{terrain} after warm start: {ev(base):.1f}", flush=True)
VARIANTS = {
    "A_trainer": dict(),
    "B_fresh_opt": dict(fresh=True),
    "C_fresh_lr3e-5": dict(fresh=True, lr=3e-5),
    "D_nofilter": dict(fresh=True, filt=False),
    "E_lr3e-5_nofilter": dict(fresh=True, lr=3e-5, filt=False),
    "F_bc100": dict(fresh=True, bcw=100.0),
}
wbuf_state = copy.deepcopy(buf)
for name in sys.argv[2:]:
    v = VARIANTS[name]
    sac, b = copy.deepcopy(base), copy.deepcopy(wbuf_state)
    if v.get("fresh"):
        sac.actor_opt = torch.optim.Adam(sac.actor.parameters(), lr=v.get("lr", 3e-4))
    out = []
    w.set_weights({k: t.detach().clone() for k, t in sac.actor.state_dict().items()}, 0)
    for u in range(0, 1000, 50):
        b.add_batch(w.collect(50, None)["batch"])
        for _ in range(50):
            st = sac.update(b.sample(256), demo=b.sample(256, first=3000), bc_weight=v.get("bcw", 10.0), bc_filter=v.get("filt", True))
        if u + 50 in (50, 250, 1000):
            out.append((u + 50, round(ev(sac), 1), round(st["bc_frac"], 2)))
        w.set_weights({k: t.detach().clone() for k, t in sac.actor.state_dict().items()}, 0)
    print(terrain, name, out, flush=True)
