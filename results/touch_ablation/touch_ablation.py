"""Do the shipped Adaptors use touch? (run by hand)

    .venv/bin/python results/touch_ablation/touch_ablation.py > results/touch_ablation/touch_ablation.log

Each Adaptor policy (sac: centralized, adaptive: decSAC) on each phase-2 terrain P1-P6, the
episodes of scripts/evaluate.py generalization (reset seeds 30000-30009, 30 s), twice: as
shipped, and with the taxel history replaced by its mean over the first run's steps on that
terrain (the level of touch kept, its moment-to-moment information removed). The centralized
actor also reads the robot state; a third run gives it the mean touch and a state whose joint
positions and IMU are their means too (the goal kept), to show what is left without touch.
"""
import json
from multiprocessing import Pool

import numpy as np

SEEDS = list(range(30000, 30010))
TERRAINS = ["P1", "P2", "P3", "P4", "P5", "P6"]


def job(args):
    method, terrain = args
    import torch
    torch.set_num_threads(1)
    from cobra_bringup.evaluation.generalization import deterministic, load_worker
    from cobra_local_nav.learning.episodes import run_episodes
    worker, _ = load_worker(method, terrain)
    act = deterministic(worker)
    seen = []

    def shipped(env, obs):
        seen.append((obs["tactile"].mean(0), obs["state"].copy()))
        return act(env, obs)
    normal = [e["return"] for e in run_episodes(worker.env, shipped, SEEDS)]
    mean_touch = np.mean([t for t, _ in seen], 0).astype(np.float32)
    mean_state = np.mean([s for _, s in seen], 0).astype(np.float32)

    def no_touch(env, obs):
        return act(env, {**obs, "tactile": np.broadcast_to(mean_touch, obs["tactile"].shape).copy()})

    def no_touch_no_body(env, obs):
        state = obs["state"].copy()
        state[:14] = mean_state[:14]              # joint positions (11) and IMU (3); the goal kept
        return act(env, {"state": state, "tactile": np.broadcast_to(mean_touch, obs["tactile"].shape).copy()})
    out = {"method": method, "terrain": terrain, "shipped": normal,
           "mean_touch": [e["return"] for e in run_episodes(worker.env, no_touch, SEEDS)]}
    if method == "sac":
        out["mean_touch_and_body"] = [e["return"] for e in run_episodes(worker.env, no_touch_no_body, SEEDS)]
    return out


if __name__ == "__main__":
    jobs = [(m, t) for m in ("sac", "adaptive") for t in TERRAINS]
    rows = []
    with Pool(2) as pool:
        for r in pool.imap(job, jobs):
            rows.append(r)
            print(json.dumps({k: (round(float(np.mean(v)), 1) if isinstance(v, list) else v) for k, v in r.items()}),
                  flush=True)
    for m in ("sac", "adaptive"):
        for key in ("shipped", "mean_touch", "mean_touch_and_body"):
            vals = [np.mean(r[key]) for r in rows if r["method"] == m and key in r]
            if vals:
                print(f"{m} {key}: mean over P1-P6 {np.mean(vals):.1f}", flush=True)
