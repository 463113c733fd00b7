"""Can the Adaptors mix the library's gaits per joint? (run by hand, about 6 min on 2 cores)

    .venv/bin/python results/gait_mixing/gait_mixing.py drift      # the gaits' phases and omegas
    .venv/bin/python results/gait_mixing/gait_mixing.py returns    # one gait against mixtures
    .venv/bin/python results/gait_mixing/gait_mixing.py returns shared   # ... on the shared phase

`drift`: CobraAdaptive-v0 on P1 with every joint on M4, 60 s from reset seeds 30000-30002:
how often each gait's omega (channel 0) has M4's sign, its mean |omega|, and how far its
channel-0 phase is from M4's over the second half (wrapped to [-pi, pi]; pi/2 on average
means uniformly spread). `returns`: 30 s episodes on P1-P6 (reset seeds 30000-30009) with
fixed choices: every joint on M4 (the best single gait on P1-P6), the front six joints on M4
and the back five on M1 (the two best sidewinding clones on T1), and every other joint on M1,
with the CPG bank's phases ``independent`` (the default) or ``shared`` (cpg.CPGBank).
"""
import sys

import numpy as np

from cobra_local_nav.learning.adaptive_env import make_adaptive_env

CHOICES = {"all M4": np.full(11, 3), "front M4, back M1": np.array([3] * 6 + [0] * 5),
           "alternating M4/M1": np.array([3, 0] * 5 + [3])}


def drift():
    env = make_adaptive_env(terrain="P1", episode_time=60.0)
    for seed in (30000, 30001, 30002):
        env.reset(seed=seed)
        omega, dphi, done = [], [], False
        while not done:
            _, _, terminated, truncated, _ = env.step(CHOICES["all M4"])
            done = terminated or truncated
            omega.append(env.bank.omega[:, 0].copy())
            dphi.append((env.bank.phi[:, 0] - env.bank.phi[3, 0] + np.pi) % (2 * np.pi) - np.pi)
        omega, dphi = np.array(omega), np.array(dphi)
        print(f"seed {seed}: omega sign as M4's (M1..M6) {np.round((np.sign(omega) == np.sign(omega[:, [3]])).mean(0), 2)}, "
              f"mean |omega| {np.round(np.abs(omega).mean(0), 2)} rad/s, "
              f"mean |phase - M4's| {np.round(np.abs(dphi[len(dphi) // 2:]).mean(0), 2)} rad", flush=True)


def returns(phase="independent"):
    for name, sel in CHOICES.items():
        means = []
        for terrain in ("P1", "P2", "P3", "P4", "P5", "P6"):
            env = make_adaptive_env(terrain=terrain, episode_time=30.0, phase=phase)
            rs = []
            for seed in range(30000, 30010):
                env.reset(seed=seed)
                total, done = 0.0, False
                while not done:
                    _, r, terminated, truncated, _ = env.step(sel)
                    total, done = total + r, terminated or truncated
                rs.append(total)
            means.append(np.mean(rs))
        print(f"{phase} phases, {name}: " + ", ".join(f"P{i + 1} {m:.1f}" for i, m in enumerate(means)) + f"; mean {np.mean(means):.1f}",
              flush=True)


if __name__ == "__main__":
    {"drift": drift, "returns": returns}[sys.argv[1]](*sys.argv[2:])
