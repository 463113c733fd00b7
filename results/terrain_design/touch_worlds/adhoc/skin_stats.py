"""Skin statistics per library gait on two whole terrains, same fields and reset seeds: does a
stone field press the skin differently from flat ground under one gait?
    COBRA_WORLDS=results/terrain_design/touch_worlds/worlds_kinds.yaml \
        .venv/bin/python results/terrain_design/touch_worlds/adhoc/skin_stats.py T1 B1"""
import sys

import numpy as np
import torch

torch.set_num_threads(1)
from cobra_local_nav.learning.oracle import OneGait  # noqa: E402
from cobra_local_nav.learning.rollout import make_env, flatten_obs  # noqa: E402
from cobra_local_nav.library import LIBRARY_WAVE_T3  # noqa: E402

terrains = sys.argv[1:]
for g, gait in enumerate(LIBRARY_WAVE_T3):
    line = [gait]
    for t in terrains:
        env = make_env({"id": "CobraAdaptive-v0", "kwargs": {"library": list(LIBRARY_WAVE_T3), "terrain": t,
                                                             "terrain_seed": 100000, "episode_time": 20.0}})
        frames = []
        for ep in range(2):
            obs, _ = env.reset(seed=30000 + ep)
            for _ in range(40):
                frames.append(flatten_obs(env.observation_space, obs)[21:].reshape(10, 207))
                obs, _, term, trunc, _ = env.step(OneGait(g)(env, obs))
                if term or trunc:
                    break
        env.close()
        f = np.concatenate(frames)            # frames x taxels
        active = (f > 1e-3).sum(1)
        line.append(f"{t}: sum {f.sum(1).mean():.1f} active {active.mean():.1f} max {f.max(1).mean():.2f} "
                    f"p99 {np.percentile(f[f > 1e-3], 99) if (f > 1e-3).any() else 0:.2f}")
    print(" | ".join(line), flush=True)
