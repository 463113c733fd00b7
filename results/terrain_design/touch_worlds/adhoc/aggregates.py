"""Does a summary of a joint's skin that ignores which taxel (counts and forces over its two links)
name the ground better than the per-taxel summary of the touch probe? Library drive, whole terrains.
    COBRA_WORLDS=results/terrain_design/touch_worlds/worlds_kinds.yaml \
        .venv/bin/python results/terrain_design/touch_worlds/adhoc/aggregates.py T1 B1"""
import sys

import numpy as np

from cobra_bringup.evaluation.touch_probe import STATE_DIM, collect, fit_probe, joint_features
from cobra_local_nav.library import LIBRARY_WAVE_T3
from cobra_local_nav.networks import joint_taxels
from cobra_sim.worlds import seed_range

terrains = sys.argv[1:]
steps = 4000
train = collect(terrains, steps, seed_range("terrain_train"), 0, LIBRARY_WAVE_T3)
val = collect(terrains, steps // 4, seed_range("terrain_eval"), 1, LIBRARY_WAVE_T3)
from cobra_local_nav.learning.rollout import make_env  # noqa: E402
_env = make_env({"id": "CobraAdaptive-v0", "kwargs": {"library": list(LIBRARY_WAVE_T3), "terrain": "T1"}})
groups = joint_taxels(_env.unwrapped.sim.layout.link, _env.unwrapped.sim.n_joints)
_env.close()
kinds = sorted(set(terrains))


def aggregates(obs):
    tax = np.clip(obs[:, STATE_DIM:STATE_DIM + 10 * 207].reshape(-1, 10, 207), 0, None)
    tax = np.concatenate([tax, np.zeros_like(tax[..., :1])], -1)
    local = tax[:, :, np.where(groups < 0, 207, groups)]            # N, H, K, P
    active = (local > 0.01).sum(-1)                                 # N, H, K
    total, peak = local.sum(-1), local.max(-1)
    per_frame = np.stack([active, np.log1p(total), np.log1p(peak)], -1)  # N, H, K, 3
    return np.concatenate([per_frame.mean(1), per_frame.std(1), per_frame.min(1), per_frame.max(1)], -1)


for name, feat in (("per-taxel", lambda o: joint_features(o, groups, 10, 207)), ("aggregates", aggregates)):
    xt, xv = feat(train["obs"]), feat(val["obs"])
    yt = np.vectorize(kinds.index)(train["joint_kind"])
    yv = np.vectorize(kinds.index)(val["joint_kind"])
    fit = fit_probe(xt.reshape(-1, xt.shape[-1]), yt.ravel(), xv.reshape(-1, xv.shape[-1]), yv.ravel())
    print(name, "joint: accuracy %.3f majority %.3f" % (fit["accuracy"], fit["majority"]))
    xw, xwv = xt.reshape(len(xt), -1), xv.reshape(len(xv), -1)
    fit = fit_probe(xw, yt[:, 5], xwv, yv[:, 5])
    print(name, "whole: accuracy %.3f" % fit["accuracy"], {k: v for k, v in fit.items() if k not in ("pred",)})
