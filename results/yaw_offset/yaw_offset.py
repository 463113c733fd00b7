"""Does a constant offset on the yaw joints turn the steered sidewinding gait? (run by hand)

    .venv/bin/python results/yaw_offset/yaw_offset.py heading T1      # heading rate, CoM speed
    .venv/bin/python results/yaw_offset/yaw_offset.py returns T1      # steered, 20 episodes
    .venv/bin/python results/yaw_offset/yaw_offset.py short T1 T2 T3  # steered, 30 s, 40 episodes

`heading`: open-loop sidewinding (omega = +5) for 20 s from 3 reset seeds, with the offset
delta on the yaw joints only, and on all joints: the robot frame's mean heading rate and the
CoM's net speed after the first 2 s. `returns`: SteeredPreset's sidewinding on CobraCPG-v0
(60 s episodes, reset seeds 30000-30019) with delta = c * sign(omega) on the yaw joints. The
env's delta bound (+-0.1 rad, BRIEF's) is widened to +-1 rad for the experiment only.
`short`: the same steering in the training episodes of the gaits (30 s, reset seeds
30000-30039, the generalization tables' episodes), c within BRIEF's bound, per terrain given.
"""
import sys

import numpy as np

from cobra_local_nav.learning.cpg_env import make_cpg_env
from cobra_local_nav.gaits import get_gait
from cobra_local_nav.learning.episodes import run_episodes, SteeredGait

YAW = np.arange(11) % 2 == 0


def env_with_wide_offsets(terrain, **kw):
    env = make_cpg_env(tactile=False, action="full", terrain=terrain, **kw)
    for bounds in (env.full_low, env.action_space.low):
        bounds[-11:] = -1.0
    for bounds in (env.full_high, env.action_space.high):
        bounds[-11:] = 1.0
    return env


def heading(terrain):
    g = get_gait("sidewinding")
    R, om, th, _ = g.cpg_inputs(11)
    for on_pitch in (False, True):
        for d in ([0.0, 0.1, 0.2, 0.3, 0.5] if not on_pitch else [-0.1, 0.1]):
            rates, speeds = [], []
            for seed in range(3):
                env = env_with_wide_offsets(terrain, episode_time=200.0)
                env.reset(seed=seed)
                a = np.concatenate([R, om, th, np.where(YAW | on_pitch, d, 0.0)])
                sim, hs, ps = env.unwrapped.sim, [], []
                for _ in range(40):                                   # 40 policy steps of 0.5 s
                    env.step(a)
                    hs.append(sim.heading())
                    ps.append(sim.com()[:2].copy())
                h = np.unwrap(np.array(hs))
                rates.append((h[-1] - h[4]) / (0.5 * 35))
                speeds.append(np.linalg.norm(ps[-1] - ps[4]) / (0.5 * 35))
            where = "all joints" if on_pitch else "the yaw joints"
            print(f"{terrain} delta {d:+.1f} on {where}: heading rate {np.round(rates, 3)} rad/s, "
                  f"net speed {np.round(speeds, 3)} m/s", flush=True)


def returns(terrain, cs=(0.0, 0.05, 0.1, 0.15, -0.1, -0.15), episode_time=60.0, episodes=20, wide=True):
    for c in cs:
        env = (env_with_wide_offsets(terrain, episode_time=episode_time) if wide else
               make_cpg_env(tactile=False, action="full", terrain=terrain, episode_time=episode_time))
        base = SteeredGait("sidewinding")

        class Offset:
            def reset(self):
                base.reset()

            def __call__(self, env, obs):
                a = base(env, obs).astype(np.float64)
                a[-11:] = np.where(YAW, c * np.sign(a[11]), 0.0)       # a[11]: omega of joint 1
                return a

        res = run_episodes(env, Offset(), range(30000, 30000 + episodes))
        r = np.array([x["return"] for x in res])
        print(f"{terrain} c = {c:+.2f}: return {r.mean():.1f} +- {r.std():.1f} (se {r.std() / np.sqrt(len(r)):.1f}), "
              f"success {np.mean([x['success'] for x in res]):.2f}", flush=True)


def short(*terrains):
    for terrain in terrains:
        returns(terrain, (0.0, 0.05, 0.1, -0.05), episode_time=30.0, episodes=40, wide=False)


if __name__ == "__main__":
    if sys.argv[1] == "short":
        short(*(sys.argv[2:] or ["T1"]))
    else:
        {"heading": heading, "returns": returns}[sys.argv[1]](sys.argv[2] if len(sys.argv) > 2 else "T1")
