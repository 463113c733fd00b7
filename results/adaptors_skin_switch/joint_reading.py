"""How well one joint's two links tell a descent (T3, T5 patches) from level ground, against the
whole skin: at every policy step of the whole-skin switch's episodes (fields 200000.., reset seeds
50000..: no evaluation uses them), each joint's reading of the tilt of its two links' resultant
contact force (cobra_local_nav.contact) three ways, and the whole skin's, each turned into a
decision at the switch's threshold and scored against the patch under the joint
(oracle.kinds_at_joints). Readings of a joint's pair (links j and j + 1):
- ``step``: summed over the policy step's frames (what oracle.SKIN_JOINT_SWITCH reads);
- ``second``: summed over the last second's frames (the Adaptor's whole history);
- ``stance``: summed over the step's frames where the pair pressed hardest (above the median);
- ``whole skin``: every link over the step (oracle.SKIN_SWITCH), the same for every joint.
Prints the share of joint-steps each decides right, then the ``step`` reading's at other
thresholds (joint_reading.txt: 10 episodes a P):

    COBRA_WORLDS=results/terrain_design/patchwork/worlds_draft.yaml .venv/bin/python \\
        results/adaptors_skin_switch/joint_reading.py [EPISODES]
"""
import sys

import numpy as np

from cobra_local_nav.contact import tilt_deg
from cobra_local_nav.learning.oracle import SKIN_SWITCH, kinds_at_joints, tilt_switch
from cobra_local_nav.learning.rollout import make_env
from cobra_local_nav.library import LIBRARY_WAVE_T3

DESCENTS = ("T3", "T5")
episodes = int(sys.argv[1]) if len(sys.argv) > 1 else 10
threshold = SKIN_SWITCH["threshold_deg"]
right = {k: [] for k in ("step", "second", "stance", "whole skin")}
truth_all, step_tilt = [], []
for terrain in ["P1", "P2", "P3", "P4", "P5", "P6"]:
    env = make_env({"id": "CobraAdaptive-v0", "kwargs": {"terrain": terrain, "episode_time": 30.0, "mixing": "onehot",
                                                         "library": list(LIBRARY_WAVE_T3), "tactile_force": True}})
    per_step = env.get_wrapper_attr("frames_per_step")
    for k in range(episodes):
        obs, _ = env.reset(seed=50000 + k, options={"terrain_seed": 200000 + k})
        switch, done = tilt_switch(LIBRARY_WAVE_T3, **SKIN_SWITCH), False
        while not done:
            want = switch(env, obs)
            obs, _, terminated, truncated, _ = env.step(want)
            done = terminated or truncated
            history = env.get_wrapper_attr("link_force_history")()              # (frames, links, 3)
            pairs = history[:, :-1] + history[:, 1:]                            # (frames, joints, 3)
            last = pairs[-per_step:]
            press = np.linalg.norm(last, axis=2)                                # (frames, joints)
            hard = press >= np.median(press, axis=0, keepdims=True)
            reading = {"step": last.sum(axis=0), "second": pairs.sum(axis=0),
                       "stance": (last * hard[..., None]).sum(axis=0)}
            whole = history[-per_step:].sum(axis=(0, 1))
            truth = np.array([kind in DESCENTS for kind in kinds_at_joints(env.unwrapped)])
            felt = np.linalg.norm(reading["step"], axis=1) >= 1.0
            for name, force in reading.items():
                right[name] += list(((tilt_deg(force) > threshold) == truth)[felt])
            right["whole skin"] += list((np.full(truth.shape, tilt_deg(whole) > threshold) == truth)[felt])
            truth_all += list(truth[felt])
            step_tilt += list(tilt_deg(reading["step"])[felt])
    env.close()
truth_all = np.asarray(truth_all)
print(f"{len(truth_all)} joint-steps that felt the ground, {truth_all.mean():.2f} of them on a descent; "
      f"threshold {threshold:g} deg")
print("| reading | decides right | on descents | on level ground |")
print("|---|---|---|---|")
for name, got in right.items():
    got = np.asarray(got)
    print(f"| {name} | {got.mean():.3f} | {got[truth_all].mean():.3f} | {got[~truth_all].mean():.3f} |")
step_tilt = np.asarray(step_tilt)
print()
print("| step reading's threshold (deg) | decides right | on descents | on level ground |")
print("|---|---|---|---|")
for th in (8, 11, 13, 15, 17, 19, 21):
    got = (step_tilt > th) == truth_all
    print(f"| {th} | {got.mean():.3f} | {got[truth_all].mean():.3f} | {got[~truth_all].mean():.3f} |")
