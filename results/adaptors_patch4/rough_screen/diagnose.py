"""The diagnostic behind the rough switch's threshold (session 35): on diagnostic fields
200000-200005 (reset seeds 50000-50005, 30 s each), each joint's reach-1 skin tilt
(oracle.skin_tilt) and its step-to-step change smoothed at 0.9, under sidewave_T3 and under
wave_T5 on every joint (one CPG phase), where the tilt smoothed as the switch smooths it (0.5)
exceeds 17 degrees; 10th-90th percentiles:

    .venv/bin/python results/adaptors_patch4/rough_screen/diagnose.py T3 T5
"""
import sys

import numpy as np
import torch

from cobra_local_nav.learning.oracle import skin_tilt
from cobra_local_nav.learning.rollout import make_env
from cobra_local_nav.library import NEXT_LIBRARY

LIBRARY = list(NEXT_LIBRARY)
Q = [10, 25, 50, 75, 90]


def episode(terrain: str, gait: str, k: int) -> tuple[np.ndarray, np.ndarray]:
    """(raw tilts, smoothed changes) of the joints past 17 degrees, over one episode's steps."""
    env = make_env({"id": "CobraAdaptive-v0", "kwargs": {"library": LIBRARY, "terrain": terrain,
                                                         "terrain_seed": 200000 + k, "episode_time": 30.0,
                                                         "phase": "shared", "tactile_force": True}})
    env.reset(seed=50000 + k)
    action = np.full(env.unwrapped.sim.n_joints, LIBRARY.index(gait))
    tilt = last = change = None
    raw, rough = [], []
    for _ in range(60):
        _, _, term, trunc, _ = env.step(action)
        now = skin_tilt(env, per_joint=True, reach=1)
        felt = np.isfinite(now)
        if tilt is None:
            tilt, last, change = np.where(felt, now, 0.0), now.copy(), np.zeros(len(now))
        else:
            tilt[felt] = 0.5 * tilt[felt] + 0.5 * now[felt]
            both = felt & np.isfinite(last)
            change[both] = 0.9 * change[both] + 0.1 * np.abs(now[both] - last[both])
            last = np.where(felt, now, last)
        on = tilt > 17.0
        raw.extend(now[on & felt])
        rough.extend(change[on])
        if term or trunc:
            break
    env.close()
    return np.asarray(raw), np.asarray(rough)


if __name__ == "__main__":
    torch.set_num_threads(1)
    for terrain in sys.argv[1:]:
        for gait in ("sidewave_T3", "wave_T5"):
            raw, rough = (np.concatenate(x) for x in zip(*(episode(terrain, gait, k) for k in range(6))))
            print(f"{terrain} {gait}: tilt {np.round(np.percentile(raw, Q), 1)} deg, smoothed change "
                  f"{np.round(np.percentile(rough, Q), 2)} deg ({len(rough)} joint-steps)", flush=True)
