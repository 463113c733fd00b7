#!/usr/bin/env python3
"""Which residual fields a gait tolerates changing from one policy step to the next: the run's
base (its config's env, the residual action at 0) with i.i.d. Gaussian noise of std STD on one
residual field at a time (then on all), redrawn every policy step (0.5 s), as SAC's warm-up and
a state-dependent actor move them, on the run's selection episodes (reset seeds 10000+,
training fields), against the base on the same episodes (paired). Writes noise_scan.csv beside
the config (or, given a config file, <stem>_noise_scan_<terrain>.csv beside it). Run:
.venv/bin/python results/residual_gaits/noise_scan.py results/residual_gaits/T6_wave 0.3 10
(docs/residual_gaits.md, "Session 21")."""

import csv
import sys
from pathlib import Path

import yaml

HERE = Path(__file__).resolve().parent
import numpy as np
import torch
from cobra_local_nav.gaits import FIELDS
from cobra_local_nav.learning.episodes import run_episodes
from cobra_local_nav.learning.rollout import make_env
from cobra_sim.worlds import seed_range

run, std, n = Path(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3])
terrain = sys.argv[4] if len(sys.argv) > 4 else run.name.split("_")[0]
torch.set_num_threads(1)
# a run folder (its config.yaml; noise_scan.csv beside it) or a config file (<stem>_noise_scan_<terrain>.csv)
config = run if run.is_file() else run / "config.yaml"
out = run.parent / f"{run.stem}_noise_scan_{terrain}.csv" if run.is_file() else run / "noise_scan.csv"
cfg = yaml.safe_load(config.read_text())
env = make_env({"id": "CobraCPG-v0", "kwargs": {**cfg["env"]["kwargs"], "terrain": terrain,
                                                 "terrain_seeds": list(seed_range("terrain_train"))}})
seeds = [10_000 + i for i in range(n)]
names = list(FIELDS) + ["yaw_offset"]


def returns(fields):
    rng = np.random.default_rng(0)

    def policy(e, obs):
        a = np.zeros(e.action_space.shape, np.float32)
        a[fields] = np.clip(rng.normal(0.0, std, len(fields)), -1, 1)
        return a
    return np.array([ep["return"] for ep in run_episodes(env, policy, seeds)])


base = returns([])
rows = []
for label, fields in [(f, [k]) for k, f in enumerate(names)] + [("all", list(range(len(names))))]:
    r = returns(fields)
    d = r - base
    sem = d.std(ddof=1) / np.sqrt(n)
    rows.append({"field": label, "noise_std": std, "return": round(float(r.mean()), 2),
                 "base": round(float(base.mean()), 2), "diff": round(float(d.mean()), 2), "sem": round(float(sem), 2),
                 "z": round(float(d.mean() / sem), 2) if sem > 0 else 0.0})
    print(rows[-1], flush=True)
with open(out, "w", newline="") as f:
    w = csv.DictWriter(f, list(rows[0]))
    w.writeheader()
    w.writerows(rows)
