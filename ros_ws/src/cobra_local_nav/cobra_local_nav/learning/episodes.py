"""Episode returns of a policy on CobraCPG-v0 with fixed reset seeds: the measure the
trainers' evaluation, the shipped manifests and scripts/evaluate.py share.

A policy is ``act(env) -> CPG action in env units``. ``SteeredGait(gait)`` gives the scripted
steering of cobra_local_nav.policy_registry on the env's own robot pose and goal (privileged, as the
stack's /odom is ground truth), so a learned gait is compared with the presets on the very
same episodes.
"""

from __future__ import annotations

import numpy as np

from cobra_local_nav.policy_registry import SteeredPreset


def run_episodes(env, policy, seeds) -> list[dict]:
    """[{return, r1, r2, success, length, seed, terrain_seed}] of one episode per seed (r1, r2:
    the sums of the two reward terms, for comparing envs whose steps differ in length). A seed
    is a reset seed, or a (terrain seed, reset seed) pair: the episode then runs on that
    heightfield (CobraTerrainEnv's reset option), so that methods meet the same episodes."""
    out = []
    for s in seeds:
        terrain_seed, s = (int(s[0]), int(s[1])) if isinstance(s, (tuple, list)) else (None, int(s))
        obs, start = env.reset(seed=s, options=None if terrain_seed is None else {"terrain_seed": terrain_seed})
        reset = getattr(policy, "reset", None)
        if reset is not None:
            reset()
        total, r1, r2, n, done, info = 0.0, 0.0, 0.0, 0, False, {}
        while not done:
            obs, r, terminated, truncated, info = env.step(policy(env, obs))
            total, n, done = total + float(r), n + 1, terminated or truncated
            r1, r2 = r1 + float(info.get("r1", 0.0)), r2 + float(info.get("r2", 0.0))
        out.append({"return": total, "r1": r1, "r2": r2, "success": bool(info.get("success", False)), "length": n,
                    "seed": s, "terrain_seed": start.get("terrain_seed")})
    return out


def episode_pairs(first_seed: int, n: int, terrain_seeds: tuple[int, int]) -> list[tuple[int, int]]:
    """The (terrain seed, reset seed) of n evaluation episodes: episode k on heightfield
    first + (k mod count) of the inclusive ``terrain_seeds`` range, with reset seed first_seed + k."""
    lo, hi = terrain_seeds
    return [(lo + k % (hi - lo + 1), first_seed + k) for k in range(n)]


def summary(returns) -> dict:
    """Mean, std, standard error of the mean: std (ddof 1) / sqrt(n) and n of a cell, with its
    per-episode returns in episode order (for paired differences)."""
    r = np.asarray(returns, float)
    n = len(r)
    sem = float(r.std(ddof=1) / np.sqrt(n)) if n > 1 else float("nan")
    return {"mean": float(r.mean()), "std": float(r.std()), "sem": sem, "n": n, "returns": [float(x) for x in r]}


def paired(a, b) -> dict:
    """The paired difference a - b of two methods' returns on the same episodes: its mean,
    standard error and their ratio (a beats b only at z >= 2: DEVELOPERS' rule)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    if a.shape != b.shape or len(a) < 2:
        raise ValueError(f"paired: expected two equal runs of >= 2 episodes, got {a.shape} and {b.shape}")
    d = a - b
    sem = float(d.std(ddof=1) / np.sqrt(len(d)))
    return {"diff": float(d.mean()), "sem": sem, "z": float(d.mean() / sem) if sem > 0 else float("nan"),
            "ratio": float(a.mean() / b.mean()) if b.mean() else float("nan"), "n": len(d)}


def actor_policy(actor):
    """A SAC actor (cobra_local_nav.networks) as a policy: its most likely action, in env units."""
    from cobra_local_nav.learning.rollout import flatten_obs
    from cobra_local_nav.networks import act, scale_action

    def policy(env, obs):
        # The bounds in float64, as RolloutWorker scales them: in this chaotic simulation a
        # 1e-7 difference in the action gives another episode, and the trainer's evaluation of
        # the same actor on the same seeds should be the same.
        low, high = env.action_space.low.astype(np.float64), env.action_space.high.astype(np.float64)
        return scale_action(act(actor, flatten_obs(env.observation_space, obs), deterministic=True), low, high)
    return policy


class SteeredGait:
    """SteeredPreset of ``gait`` as a CobraCPG-v0 policy."""

    def __init__(self, gait: str):
        self.gait = gait
        self.reset()

    def reset(self):
        self.steer = SteeredPreset(self.gait)

    def __call__(self, env, obs):
        """The action in the env's own kind: the 43 CPG inputs, or the 6 wave parameters."""
        base = env.unwrapped                        # CobraTerrainEnv under the CPG wrapper
        x, y, _, yaw = base.sim.robot_frame()
        gx, gy = base.goal_pos[:2]
        d = self.steer.act(x, y, yaw, gx, gy)
        if env.get_wrapper_attr("action_kind") == "wave":
            return self.steer.gait.wave(float(d.omega[0]), float(d.R.any())).astype(np.float32)
        return np.concatenate([d.R, d.omega, d.theta, d.delta]).astype(np.float32)
