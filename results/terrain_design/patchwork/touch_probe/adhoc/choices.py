import sys, numpy as np, torch
torch.set_num_threads(1)
from safetensors.torch import load_file
from cobra_local_nav.learning.rollout import make_env, make_actor, flatten_obs
from cobra_local_nav.library import LIBRARY_WAVE_T3
path = sys.argv[1]
env = make_env({"id": "CobraAdaptive-v0", "kwargs": {"library": list(LIBRARY_WAVE_T3), "terrain": "P1", "terrain_seed": 100000, "episode_time": 30.0}})
actor = make_actor({"kind": "adaptors", "arch": "dec"}, env)
sd = load_file(path); actor.load_state_dict({k.removeprefix("actor."): v for k, v in sd.items()} if any(k.startswith("actor.") for k in sd) else sd)
obs, _ = env.reset(seed=30000)
for t in range(60):
    x = torch.as_tensor(flatten_obs(env.observation_space, obs))[None]
    with torch.no_grad(): p = torch.softmax(actor(x)[0], -1)
    a = p.argmax(-1).numpy()
    if t % 10 == 0: print(t, a.tolist(), np.round(p.max(-1).values.numpy(), 2).tolist())
    obs, r, te, tr, info = env.step(a)
