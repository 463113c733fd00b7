"""How well a clone of the tilt switch copies it, on states it did not train on: the teacher
(the run's switch; oracle.TILT_SWITCH by default) drives on EPISODES episodes of each terrain, on
fields 200000.. with reset seeds 50000.. (outside worlds.yaml's training and evaluation ranges),
and at every policy step the run's selected actor (best_actor.safetensors, deterministic) is asked what it would choose.
Prints, per terrain, the share of joint choices that agree with the teacher and the clone's
choice shares; with --train, the same on the run's own warm-up data (its full checkpoint).

    COBRA_WORLDS=results/terrain_design/patchwork/worlds_draft.yaml .venv/bin/python \
        results/adaptors_tilt_clone/agreement.py RUN_FOLDER [EPISODES] [--train]
"""
import json
import sys
from pathlib import Path

import numpy as np
import torch
from safetensors.torch import load_file

from cobra_local_nav.learning.oracle import TILT_SWITCH, tilt_switch
from cobra_local_nav.learning.rollout import flatten_obs, make_actor, make_env

torch.set_num_threads(1)
args = [a for a in sys.argv[1:] if not a.startswith("--")]
run, episodes = Path(args[0]), int(args[1]) if len(args) > 1 else 6
cfg = json.loads((run / "config.json").read_text())
kwargs, arch = cfg["env"]["kwargs"], cfg["train"]["adaptors"]
library = kwargs["library"]


def choices(actor, obs: np.ndarray) -> np.ndarray:
    with torch.no_grad():
        return torch.cat([actor(torch.as_tensor(obs[i:i + 500])).argmax(-1)
                          for i in range(0, len(obs), 500)]).numpy()


actor = None
for terrain in kwargs["terrain"]:
    env = make_env({"id": cfg["env"]["id"], "kwargs": {**kwargs, "terrain": terrain}})
    if actor is None:
        actor = make_actor({"kind": "adaptors", "arch": arch}, env)
        actor.load_state_dict(load_file(str(run / "best_actor.safetensors")))
        if "--train" in sys.argv:
            ckpt = run / "checkpoints" / (run / "checkpoints" / "latest").read_text().strip()
            with np.load(ckpt / "replay.npz") as z:
                n = cfg["train"]["start_steps"]
                obs, act = z["obs"][:n], z["act"][:n].astype(int)
            teacher = np.array([np.bincount(r, minlength=len(library)).argmax() for r in act])  # the whole-body choice
            print(f"warm-up data ({n} steps): agreement {(choices(actor, obs) == teacher[:, None]).mean():.3f}")
    agree, shares = [], np.zeros(len(library))
    for k in range(episodes):
        obs, _ = env.reset(seed=50000 + k, options={"terrain_seed": 200000 + k})
        switch, done = tilt_switch(library, **{**TILT_SWITCH, **cfg["train"].get("switch", {})}), False   # the run's teacher
        while not done:
            want = switch(env, obs)
            got = choices(actor, flatten_obs(env.observation_space, obs)[None])[0]
            agree.append((got == want).mean())
            shares += np.bincount(got, minlength=len(library))
            obs, _, terminated, truncated, _ = env.step(want)
            done = terminated or truncated
    env.close()
    print(f"{terrain}: agreement {np.mean(agree):.3f} over {len(agree)} steps; the clone's choices "
          + ", ".join(f"{g} {s:.2f}" for g, s in zip(library, shares / shares.sum()) if s > 0))
