"""Is the per-patch oracle's gain within reach of proprioception? A scripted whole-body switcher
that reads no map: the tilt of the plane through the 12 link positions (what the IMU and the
joint encoders give), smoothed over policy steps; above THRESHOLD degrees the body runs the
rolling wave ROLL, else the sidewinding gait LEVEL. On draft 2's P1-P6 (COBRA_WORLDS), on the
first EPISODES held-out episodes of premise_40.json (or of the patches JSON given last), paired
with the oracle and the gaits there.
    COBRA_WORLDS=results/terrain_design/patchwork/worlds_draft.yaml .venv/bin/python \
        results/terrain_design/patchwork/adhoc/tilt_switch.py 20 12 wave_T5 residual_T6 [REF.json]"""
import json
import sys

import numpy as np
import torch

torch.set_num_threads(1)
from cobra_local_nav.learning.episodes import run_episodes  # noqa: E402
from cobra_local_nav.learning.rollout import make_env  # noqa: E402
from cobra_local_nav.library import LIBRARY_WAVE_T3  # noqa: E402

episodes, threshold, roll, level = int(sys.argv[1]), float(sys.argv[2]), sys.argv[3], sys.argv[4]
ref = json.load(open(sys.argv[5] if len(sys.argv) > 5 else "results/terrain_design/patchwork/premise_40.json"))
seeds = [tuple(e) for e in ref["episodes"][:episodes]]
library = list(LIBRARY_WAVE_T3)


class TiltSwitch:
    def __init__(self):
        self.tilt = None

    def __call__(self, env, obs):
        sim = env.unwrapped.sim
        p = sim.link_positions()
        a = np.c_[p[:, 0], p[:, 1], np.ones(len(p))]
        gx, gy, _ = np.linalg.lstsq(a, p[:, 2], rcond=None)[0]
        tilt = np.degrees(np.arctan(np.hypot(gx, gy)))
        self.tilt = tilt if self.tilt is None else 0.5 * self.tilt + 0.5 * tilt
        return np.full(sim.n_joints, library.index(roll if self.tilt > threshold else level), np.int64)


rows = []
for terrain in ["P1", "P2", "P3", "P4", "P5", "P6"]:
    env = make_env({"id": "CobraAdaptive-v0", "kwargs": {"library": library, "terrain": terrain,
                                                         "terrain_seed": seeds[0][0], "episode_time": 30.0}})
    got = []
    for s in seeds:
        policy = TiltSwitch()
        got.append(run_episodes(env, policy, [s])[0]["return"])
    env.close()
    got = np.array(got)
    r = ref["returns"]
    oracle = np.array(r["oracle"][terrain]["returns"][:episodes])
    best = max(library, key=lambda m: np.mean(r[m][terrain]["returns"][:episodes]))
    single = np.array(r[best][terrain]["returns"][:episodes])
    d_o, d_s = got - oracle, got - single
    se = lambda d: d.std(ddof=1) / np.sqrt(len(d))  # noqa: E731
    line = (f"{terrain}: switch {got.mean():.1f}  oracle {oracle.mean():.1f} (switch - oracle {d_o.mean():+.1f} ± {se(d_o):.1f})"
            f"  best single {best} {single.mean():.1f} (switch - single {d_s.mean():+.1f} ± {se(d_s):.1f})")
    print(line, flush=True)
