#!/usr/bin/env python3
"""Is our SAC sound? Its learning curve beside Stable-Baselines3's SAC on the same env, the
same budget, the same network sizes and hyperparameters, over several seeds.

    python3 scripts/compare_sb3.py                              # Pendulum-v1, 8k steps, seeds 0-2
    python3 scripts/compare_sb3.py --env CobraCPG-v0 --steps 20000 --seeds 0

Both learners see the same schedule: --start-steps uniform random actions, then one update per
env step with batch 256, lr 3e-4, gamma 0.99, tau 0.005, automatic temperature from 0.2 (SB3's
ent_coef "auto_0.2"), 256x256 networks. Each is evaluated every --eval-every steps on the same
fixed-seed episodes with the deterministic action. Writes results/sac_vs_sb3_<env>.csv and
.png and prints the final table; README "Learning" quotes it.
"""

from __future__ import annotations

import argparse
import csv
import sys
import time
from pathlib import Path

from _bootstrap import ROOT, bootstrap


def env_kwargs(env_id: str) -> dict:
    return {"tactile": False, "episode_time": 30.0, "terrain": "T1"} if env_id == "CobraCPG-v0" else {}


def mean_return(env, policy, seeds) -> float:
    import numpy as np
    total = []
    for s in seeds:
        obs, _ = env.reset(seed=s)
        ret, done = 0.0, False
        while not done:
            obs, r, term, trunc, _ = env.step(policy(obs))
            ret, done = ret + float(r), term or trunc
        total.append(ret)
    return float(np.mean(total))


def run_ours(env_id, steps, start, every, seed, eval_seeds):
    import gymnasium as gym
    import cobra_local_nav.learning  # noqa: F401  (registers CobraCPG-v0, CobraAdaptive-v0)
    from cobra_local_nav.learning.replay import ReplayBuffer
    from cobra_local_nav.learning.sac import SAC, SACConfig
    from cobra_local_nav.networks import act, scale_action
    import numpy as np
    env, eval_env = gym.make(env_id, **env_kwargs(env_id)), gym.make(env_id, **env_kwargs(env_id))
    low, high = env.action_space.low, env.action_space.high
    sac = SAC(env.observation_space.shape[0], env.action_space.shape[0], SACConfig(), seed)
    buf = ReplayBuffer(env.observation_space.shape[0], env.action_space.shape[0], steps, seed)
    rng = np.random.default_rng(seed)
    obs, _ = env.reset(seed=seed)
    curve = []
    for t in range(1, steps + 1):
        a = rng.uniform(-1, 1, env.action_space.shape[0]) if t <= start else act(sac.actor, obs)
        nxt, r, term, trunc, _ = env.step(scale_action(a, low, high))
        buf.add_batch({"obs": [obs], "act": [a], "rew": [r], "next_obs": [nxt], "done": [float(term)]})
        obs = nxt if not (term or trunc) else env.reset()[0]
        if t > start:
            sac.update(buf.sample(256))
        if t % every == 0:
            curve.append((t, mean_return(eval_env, lambda o: scale_action(act(sac.actor, o, True), low, high), eval_seeds)))
    return curve


def run_sb3(env_id, steps, start, every, seed, eval_seeds):
    import gymnasium as gym
    import cobra_local_nav.learning  # noqa: F401  (registers CobraCPG-v0, CobraAdaptive-v0)
    from stable_baselines3 import SAC
    from stable_baselines3.common.callbacks import BaseCallback
    env, eval_env = gym.make(env_id, **env_kwargs(env_id)), gym.make(env_id, **env_kwargs(env_id))
    curve = []

    class Eval(BaseCallback):
        def _on_step(self):
            if self.num_timesteps % every == 0:
                curve.append((self.num_timesteps, mean_return(
                    eval_env, lambda o: self.model.predict(o, deterministic=True)[0], eval_seeds)))
            return True

    model = SAC("MlpPolicy", env, learning_rate=3e-4, buffer_size=steps, learning_starts=start, batch_size=256,
                tau=0.005, gamma=0.99, train_freq=1, gradient_steps=1, ent_coef="auto_0.2",
                policy_kwargs={"net_arch": [256, 256]}, seed=seed, device="cpu", verbose=0)
    model.learn(total_timesteps=steps, callback=Eval())
    return curve


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--env", default="Pendulum-v1", choices=["Pendulum-v1", "CobraCPG-v0"])
    p.add_argument("--steps", type=int, default=8000)
    p.add_argument("--start-steps", type=int, default=1000)
    p.add_argument("--eval-every", type=int, default=1000)
    p.add_argument("--eval-episodes", type=int, default=5)
    p.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    p.add_argument("--out", type=Path, default=ROOT / "results")
    args = p.parse_args()
    if args.steps < args.eval_every or args.start_steps >= args.steps or args.eval_every < 1:
        p.error("need 1 <= --eval-every <= --steps and --start-steps < --steps")
    if args.eval_episodes < 1 or min(args.seeds) < 0:
        p.error("--eval-episodes must be >= 1 and --seeds >= 0")
    bootstrap()
    import numpy as np
    import torch
    torch.set_num_threads(1)
    eval_seeds = [10_000 + i for i in range(args.eval_episodes)]
    rows = []
    for seed in args.seeds:
        for name, fn in (("ours", run_ours), ("sb3", run_sb3)):
            t0 = time.monotonic()
            curve = fn(args.env, args.steps, args.start_steps, args.eval_every, seed, eval_seeds)
            wall = time.monotonic() - t0
            rows += [{"algo": name, "seed": seed, "env_steps": s, "eval_return": round(v, 3), "wall_s": round(wall, 1)}
                     for s, v in curve]
            print(f"{name} seed {seed}: final eval return {curve[-1][1]:.2f} ({wall:.0f} s)", flush=True)
    args.out.mkdir(parents=True, exist_ok=True)
    stem = args.out / f"sac_vs_sb3_{args.env}"
    with open(stem.with_suffix(".csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 3.5))
    print(f"\n{args.env}, {args.steps} steps, seeds {args.seeds}: eval return mean ± std over seeds")
    for name in ("ours", "sb3"):
        steps = sorted({r["env_steps"] for r in rows if r["algo"] == name})
        vals = np.array([[r["eval_return"] for r in rows if r["algo"] == name and r["env_steps"] == s] for s in steps])
        ax.plot(steps, vals.mean(1), label=f"{name} (mean of {vals.shape[1]} seeds)")
        ax.fill_between(steps, vals.min(1), vals.max(1), alpha=0.2)
        print(f"  {name:5s} " + "  ".join(f"{s}: {m:.1f}±{sd:.1f}" for s, m, sd in zip(steps, vals.mean(1), vals.std(1))))
    ax.set_xlabel("env steps")
    ax.set_ylabel("evaluation return")
    ax.set_title(f"SAC: ours vs Stable-Baselines3 on {args.env}")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(stem.with_suffix(".png"), dpi=100)
    print(f"wrote {stem}.csv and .png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
