"""Two sweeps of the skin switches, on fields no evaluation uses (200000.., reset seeds 50000..),
each variant paired with a baseline switch on the same episodes; a line per P:

- ``threshold``: the switch on the skin's tilt (source skin) at several thresholds against the
  tilt switch (oracle.TILT_SWITCH, the body's tilt): how SKIN_SWITCH's 11 degrees was chosen
  (threshold_sweep.txt: 16 episodes, 9, 11, 13 degrees);
- ``smoothing``: the per-joint switch (oracle.SKIN_JOINT_SWITCH) at several smoothings s
  (t <- s t + (1 - s) tilt, per joint) against the whole-skin switch (SKIN_SWITCH): does a longer
  memory keep joints that each follow their own links together? (joint_smoothing.txt: 12
  episodes, s = 0.5, 0.8, 0.9).

    COBRA_WORLDS=results/terrain_design/patchwork/worlds_draft.yaml .venv/bin/python \\
        results/adaptors_skin_switch/switch_sweep.py threshold|smoothing EPISODES VALUE...
"""
import sys

import numpy as np

from cobra_local_nav.learning.episodes import paired, run_episodes
from cobra_local_nav.learning.oracle import SKIN_JOINT_SWITCH, SKIN_SWITCH, TILT_SWITCH, tilt_switch
from cobra_local_nav.learning.rollout import make_env

LIBRARY = ["residual_T1", "residual_T2", "wave_T3", "residual_T4", "wave_T5", "residual_T6"]
SWEEPS = {  # kind: (baseline name, baseline switch, variant name, variant switch of a value)
    "threshold": ("body", TILT_SWITCH, "skin", lambda v: {**TILT_SWITCH, "source": "skin", "threshold_deg": v}),
    "smoothing": ("whole skin", SKIN_SWITCH, "per joint s=", lambda v: {**SKIN_JOINT_SWITCH, "smoothing": v}),
}
kind, n_ep, values = sys.argv[1], int(sys.argv[2]), [float(v) for v in sys.argv[3:]]
if kind not in SWEEPS or not values:
    raise SystemExit(f"usage: switch_sweep.py {'|'.join(SWEEPS)} EPISODES VALUE...")
base_name, base_switch, name, variant = SWEEPS[kind]
for terrain in ["P1", "P2", "P3", "P4", "P5", "P6"]:
    env = make_env({"id": "CobraAdaptive-v0", "kwargs": {"terrain": terrain, "episode_time": 30.0, "mixing": "onehot",
                                                         "library": LIBRARY}})
    seeds = [(200000 + k, 50000 + k) for k in range(n_ep)]
    base = [e["return"] for e in run_episodes(env, tilt_switch(LIBRARY, **base_switch), seeds)]
    line = f"{terrain} {base_name} {np.mean(base):.1f}"
    for v in values:
        r = [e["return"] for e in run_episodes(env, tilt_switch(LIBRARY, **variant(v)), seeds)]
        d = paired(r, base)
        line += f" | {name}{':' if kind == 'threshold' else ''}{v:g} {np.mean(r):.1f} d {d['diff']:+.1f} z {d['z']:+.1f}"
    print(line, flush=True)
    env.close()
