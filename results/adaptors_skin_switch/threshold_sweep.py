"""How the skin switch's threshold was chosen, on fields no evaluation uses (200000.., reset seeds
50000..): the tilt switch (oracle.TILT_SWITCH, the body's tilt) against the same switch on the
skin's tilt (source skin) at several thresholds, paired on the same episodes. Prints a line per P
(threshold_sweep.txt: 16 episodes, thresholds 9, 11, 13 degrees):

    COBRA_WORLDS=results/terrain_design/patchwork/worlds_draft.yaml .venv/bin/python \\
        results/adaptors_skin_switch/threshold_sweep.py EPISODES THRESHOLD...
"""
import sys

import numpy as np

from cobra_local_nav.learning.episodes import paired, run_episodes
from cobra_local_nav.learning.oracle import TILT_SWITCH, tilt_switch
from cobra_local_nav.learning.rollout import make_env

LIBRARY = ["residual_T1", "residual_T2", "wave_T3", "residual_T4", "wave_T5", "residual_T6"]
n_ep, thresholds = int(sys.argv[1]), [float(t) for t in sys.argv[2:]]
for terrain in ["P1", "P2", "P3", "P4", "P5", "P6"]:
    env = make_env({"id": "CobraAdaptive-v0", "kwargs": {"terrain": terrain, "episode_time": 30.0, "mixing": "onehot",
                                                         "library": LIBRARY}})
    seeds = [(200000 + k, 50000 + k) for k in range(n_ep)]
    body = [e["return"] for e in run_episodes(env, tilt_switch(LIBRARY, **TILT_SWITCH), seeds)]
    line = f"{terrain} body {np.mean(body):.1f}"
    for th in thresholds:
        skin = tilt_switch(LIBRARY, **{**TILT_SWITCH, "source": "skin", "threshold_deg": th})
        r = [e["return"] for e in run_episodes(env, skin, seeds)]
        d = paired(r, body)
        line += f" | skin:{th:g} {np.mean(r):.1f} d {d['diff']:+.1f} z {d['z']:+.1f}"
    print(line, flush=True)
    env.close()
