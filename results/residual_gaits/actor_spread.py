#!/usr/bin/env python3
"""How much a residual run's deterministic actor moves its correction from state to state: the
actor of a compact checkpoint (its sac.pt, not the best actor) on 4 training-field episodes of
its terrain, and per action field the mean, the spread across the episodes' states and the mean
size. Run: .venv/bin/python results/residual_gaits/actor_spread.py results/residual_gaits/T3_kappa T3
(T3_kappa and T3_smooth: docs/residual_gaits.md, "Session 20")."""

import sys
from pathlib import Path

import yaml

HERE = Path(__file__).resolve().parent
import numpy as np
import torch
from cobra_local_nav.learning.episodes import run_episodes
from cobra_local_nav.learning.rollout import flatten_obs, make_env
from cobra_local_nav.networks import SquashedGaussianActor

run, terrain = Path(sys.argv[1]), sys.argv[2]
torch.set_num_threads(1)
cfg = yaml.safe_load((run / "config.yaml").read_text())
kwargs = {k: v for k, v in cfg["env"]["kwargs"].items() if k != "terrain_seeds"}   # each episode names its field
env = make_env({"id": "CobraCPG-v0", "kwargs": {**kwargs, "terrain": terrain}})
actor = SquashedGaussianActor(env.observation_space.shape[0], env.action_space.shape[0], tuple(cfg["train"]["sac"]["hidden"]))
actor.load_state_dict(torch.load(run / "compact" / "sac.pt", weights_only=False)["actor"])
actions = []


def policy(e, obs):
    with torch.no_grad():
        a, _ = actor(torch.as_tensor(flatten_obs(e.observation_space, obs))[None], deterministic=True)
    actions.append(a[0].numpy())
    return actions[-1]


episodes = run_episodes(env, policy, [(5000 + k, 10000 + k) for k in range(4)])
A = np.array(actions)
print("returns", [round(e["return"], 1) for e in episodes])
print("mean a  ", np.round(A.mean(0), 3))
print("spread a", np.round(A.std(0), 3))
print("mean |a|", np.round(np.abs(A).mean(0), 3))
