"""What the skin says of the slope: at every policy step of the tilt switch's episodes (fields
200000.., reset seeds 50000..: no evaluation uses them), for each link that feels at least 5 N, the
tilt of its resultant contact force (cobra_local_nav.contact, from the taxels' forces and
positions) against the heightfield's slope under the link (central differences over 5 cm), and
the tilt switch's own reading (the plane through the link positions, smoothed). Prints the
medians per bin of the true slope (skin_slope.txt: 10 episodes a P):

    COBRA_WORLDS=results/terrain_design/patchwork/worlds_draft.yaml .venv/bin/python \\
        results/adaptors_skin_switch/skin_slope.py [EPISODES]
"""
import sys

import numpy as np

from cobra_local_nav.contact import tilt_deg
from cobra_local_nav.learning.oracle import TILT_SWITCH, tilt_switch
from cobra_local_nav.learning.rollout import make_env

LIBRARY = ["residual_T1", "residual_T2", "wave_T3", "residual_T4", "wave_T5", "residual_T6"]
episodes = int(sys.argv[1]) if len(sys.argv) > 1 else 10
true, skin, body = [], [], []
for terrain in ["P1", "P2", "P3", "P4", "P5", "P6"]:
    env = make_env({"id": "CobraAdaptive-v0", "kwargs": {"terrain": terrain, "episode_time": 30.0, "mixing": "onehot",
                                                         "library": LIBRARY}})
    for k in range(episodes):
        obs, _ = env.reset(seed=50000 + k, options={"terrain_seed": 200000 + k})
        switch, done = tilt_switch(LIBRARY, **TILT_SWITCH), False
        while not done:
            want = switch(env, obs)
            base = env.unwrapped
            force = env.get_wrapper_attr("link_force_history")()[-1]          # the newest frame
            pos, h = base.sim.link_positions(), 0.05
            gx = (base.world.height_at(pos[:, 0] + h, pos[:, 1]) - base.world.height_at(pos[:, 0] - h, pos[:, 1])) / (2 * h)
            gy = (base.world.height_at(pos[:, 0], pos[:, 1] + h) - base.world.height_at(pos[:, 0], pos[:, 1] - h)) / (2 * h)
            felt = np.linalg.norm(force, axis=1) >= 5.0
            true += list(np.degrees(np.arctan(np.hypot(gx, gy)))[felt])
            skin += list(tilt_deg(force)[felt])
            body += [float(switch.tilt[0])] * int(felt.sum())
            obs, _, terminated, truncated, _ = env.step(want)
            done = terminated or truncated
    env.close()
true, skin, body = (np.asarray(v) for v in (true, skin, body))
print(f"{len(true)} link readings; correlation with the true slope: skin {np.corrcoef(true, skin)[0, 1]:.2f}, "
      f"the body's tilt {np.corrcoef(true, body)[0, 1]:.2f}")
print("| slope under the link (deg) | readings | skin: median (quartiles) | body's tilt: median |")
print("|---|---|---|---|")
for lo, hi in [(0, 5), (5, 10), (10, 15), (15, 20), (20, 30)]:
    m = (true >= lo) & (true < hi)
    if m.any():
        q1, q2, q3 = np.quantile(skin[m], [0.25, 0.5, 0.75])
        print(f"| {lo}-{hi} | {m.sum()} | {q2:.1f} ({q1:.1f}-{q3:.1f}) | {np.median(body[m]):.1f} |")
