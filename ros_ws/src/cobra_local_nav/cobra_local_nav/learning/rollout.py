"""Rollout workers: each runs its own simulator with a copy of the actor and returns chunks
of transitions to the learner (paper Fig. 7). The same class runs in the learner's process
(``--workers 0``) or as a Ray actor (``cluster.ray_worker_class``), so both paths share one code.

A worker tags every chunk with the version of the weights that produced it, so the learner
can measure staleness (learner version - chunk version).
"""

from __future__ import annotations

import sys
import uuid

import numpy as np
import torch

from cobra_local_nav.learning.sac import colored_noise

from cobra_local_nav.networks import SquashedGaussianActor, act, scale_action, unscale_action

NOISE = {"white": 0.0, "pink": 1.0, "red": 2.0}     # exploration: the beta of colored_noise
NOISE_STEPS = 256                                    # the noise drawn at once (then drawn afresh)


def flatten_obs(space, obs) -> np.ndarray:
    """A Dict observation flattened as gymnasium does (keys sorted: state, then tactile)."""
    from gymnasium import spaces
    return spaces.flatten(space, obs).astype(np.float32) if isinstance(space, spaces.Dict) else obs


def make_actor(spec: dict, env):
    """The actor module that ``spec`` names, sized for ``env``'s spaces:
    {"kind": "gaussian", "hidden": [...]}  a SAC actor (continuous actions); an optional
        "noise" (white, pink, red: NOISE) colours its exploration along each episode;
    {"kind": "adaptors", "arch": "dec" | "central" | "state"}  the Adaptors (networks.adaptor_net),
        with an optional "reach" (dec: the links each joint reads beyond its two)."""
    from gymnasium import spaces
    obs_dim = int(spaces.flatdim(env.observation_space))
    if spec["kind"] == "gaussian":
        return SquashedGaussianActor(obs_dim, int(np.prod(env.action_space.shape)), tuple(spec["hidden"]))
    if spec["kind"] == "adaptors":
        from cobra_local_nav.networks import adaptor_net
        history, n_tax = env.observation_space["tactile"].shape
        K, m = len(env.action_space.nvec), int(env.action_space.nvec[0])
        return adaptor_net(spec["arch"], history, n_tax, K, m, env.unwrapped.sim.layout.link,
                           force="tactile_force" in env.observation_space.spaces, reach=spec.get("reach", 0))
    raise ValueError(f"actor spec: unknown {spec!r}")



def make_env(spec: dict):
    """An env from a picklable spec {"id": gym id, "kwargs": {...}}; imports register the ids."""
    import gymnasium as gym
    import cobra_sim.env  # noqa: F401  (registers CobraTerrain-v0, CobraJoint-v0; this package the others)
    return gym.make(spec["id"], **spec.get("kwargs", {}))


def _ray_node_id() -> str | None:
    """The id of the Ray node this process runs on, or None outside a Ray worker or driver."""
    if "ray" not in sys.modules:
        return None
    import ray
    return ray.get_runtime_context().get_node_id() if ray.is_initialized() else None


def swap_gaits(rng, selection: np.ndarray, m: int, noise: float) -> np.ndarray:
    """``selection`` (one gait index per joint) with each joint switched to a uniform gait of
    the ``m`` with probability ``noise`` (the library warm-up's deviations from agreement)."""
    selection = selection.copy()
    swap = rng.random(selection.size) < noise
    selection[swap] = rng.integers(0, m, int(swap.sum()))
    return selection


class RolloutWorker:
    def __init__(self, env_spec: dict, actor_spec: dict, seed: int, worker_id: int = 0,
                 warmup_noise: float = 0.1, warmup_hold: int = 10, warmup_switch: dict | None = None):
        torch.set_num_threads(1)
        self.env = make_env(env_spec)
        self.discrete = actor_spec["kind"] == "adaptors"
        if self.discrete:
            self.nvec = self.env.action_space.nvec.astype(np.int64)
            self.act_dim = len(self.nvec)
        else:
            self.low = self.env.action_space.low.astype(np.float64)
            self.high = self.env.action_space.high.astype(np.float64)
            self.act_dim = int(np.prod(self.env.action_space.shape))
        self.actor = make_actor(actor_spec, self.env)
        self.version = -1
        self.incarnation = uuid.uuid4().hex     # new each time Ray re-runs the constructor
        self.worker_id = worker_id
        self.node = _ray_node_id()
        self.rng = np.random.default_rng([seed, worker_id])
        self.episode_seed = int(self.rng.integers(2**31))
        self.warmup_noise = float(warmup_noise)
        self.warmup_hold = int(warmup_hold)
        self.warmup_switch = warmup_switch     # "tilt_switch": oracle.TiltSwitch's kwargs, gaits by name
        self.teacher = None
        self.gait_teachers = {}
        noise = actor_spec.get("noise", "white")
        if noise not in NOISE:
            raise ValueError(f"actor spec: noise must be one of {list(NOISE)}, got {noise!r}")
        self.beta = NOISE[noise]
        self._reset()

    def _reset(self) -> None:
        self.obs = flatten_obs(self.env.observation_space, self.env.reset(seed=self.episode_seed)[0])
        self.ep_return, self.ep_len = 0.0, 0
        self.teacher = None                       # the scripted teacher starts afresh
        self.hold_left, self.hold_gait = 0, 0     # the library warm-up starts a new segment
        self.noise, self.noise_at = None, 0       # colored exploration noise starts afresh

    def _warmup_action(self, warmup: str) -> np.ndarray:
        """A warm-up action: uniform (``random``, SAC's usual start); on CobraAdaptive-v0,
        ``library``: the whole body on one gait of the library, drawn afresh every
        ``warmup_hold`` steps, each joint switched to a uniform gait with probability
        ``warmup_noise`` (coherent gaits, so the critics see what each gait is worth where,
        and the deviations from agreement around them; for the softmax mixing, logits of +1
        on the chosen gait and -1 elsewhere); for SAC, ``scripted_<gait>``: that
        scripted gait steered toward the goal (episodes.SteeredGait, the teacher of the
        behaviour-cloning start), or a shipped library gait ``M<i>`` (the curriculum's next
        round), plus Gaussian noise of std ``warmup_noise``, in [-1, 1]; on CobraAdaptive-v0,
        ``tilt_switch``: oracle.TiltSwitch (the whole body on one gait when tilted, another when
        level; the cloned warm start's teacher), each joint swapped as for ``library``."""
        if warmup == "base":            # a residual action: the base gait, plus noise
            return np.clip(self.rng.normal(0.0, self.warmup_noise, self.act_dim), -1.0, 1.0)
        if warmup == "random":
            if self.discrete:
                return self.rng.integers(0, self.nvec).astype(np.float64)
            return self.rng.uniform(-1.0, 1.0, self.act_dim)
        if warmup == "library":
            try:
                n, m = self.env.get_wrapper_attr("n"), self.env.get_wrapper_attr("m")
            except AttributeError:
                raise ValueError("warmup 'library' needs CobraAdaptive-v0 (the gait library to "
                                 f"choose from), not {self.env.spec.id if self.env.spec else self.env}") from None
            if self.hold_left <= 0:
                self.hold_gait, self.hold_left = int(self.rng.integers(m)), self.warmup_hold
            self.hold_left -= 1
            sel = swap_gaits(self.rng, np.full(n, self.hold_gait, dtype=np.int64), m, self.warmup_noise)
            if self.discrete:
                return sel.astype(np.float64)
            logits = -np.ones((n, m))                   # the softmax ablation: the same choices
            logits[np.arange(n), sel] = 1.0             # as (nearly) one-hot logits, in [-1, 1]
            return logits.reshape(-1)
        if warmup == "tilt_switch":
            if self.teacher is None:
                self.teacher = self._tilt_switch()
            sel = self.teacher(self.env, None)
            return swap_gaits(self.rng, sel, int(self.nvec[0]), self.warmup_noise).astype(np.float64)
        if self.teacher is None:
            self.teacher = self._teacher(warmup)
        return np.clip(self.teacher(self.obs) + self.rng.normal(0.0, self.warmup_noise, self.act_dim), -1.0, 1.0)

    def _teacher(self, warmup: str):
        """The warm-up teacher as obs -> action in [-1, 1]: ``scripted_<gait>`` steered toward
        the goal (stateful: a fresh one per episode), or a shipped gait (learning.teachers.gait_teachers:
        its deterministic actor, loaded once: the curriculum's next round starts from it)."""
        if warmup.startswith("scripted_"):
            from cobra_local_nav.learning.episodes import SteeredGait
            gait = SteeredGait(warmup.removeprefix("scripted_"))
            return lambda obs: unscale_action(gait(self.env, obs), self.low, self.high)
        if warmup not in self.gait_teachers:
            from cobra_local_nav.learning.teachers import load_teacher
            self.gait_teachers[warmup] = load_teacher(warmup, self.env)
        actor = self.gait_teachers[warmup]
        return lambda obs: act(actor, obs, deterministic=True)

    def _tilt_switch(self):
        """oracle.TiltSwitch from ``warmup_switch`` (oracle.tilt_switch's kwargs: its two gaits by
        name in the env's library): a fresh one per episode."""
        from cobra_local_nav.learning.oracle import tilt_switch
        if not self.discrete or self.warmup_switch is None:
            raise ValueError("warmup 'tilt_switch' needs the Adaptors' onehot env (CobraAdaptive-v0) and its "
                             "switch (TrainConfig.switch)")
        return tilt_switch([g.name for g in self.env.get_wrapper_attr("library")], **self.warmup_switch)

    def set_weights(self, tensors: dict, version: int) -> int:
        self.actor.load_state_dict(tensors)
        self.version = int(version)
        return self.version

    def policy_action(self, obs, deterministic: bool = False) -> np.ndarray:
        """The actor's action for one flat observation: in [-1, 1] (continuous), or the
        option indices (Adaptors: sampled from each head's softmax, or its most likely)."""
        if not self.discrete:
            eps = None
            if not deterministic and self.beta > 0:        # correlated along the episode
                if self.noise is None or self.noise_at >= len(self.noise):
                    self.noise, self.noise_at = colored_noise(self.beta, NOISE_STEPS, self.act_dim, self.rng), 0
                eps, self.noise_at = self.noise[self.noise_at], self.noise_at + 1
            return act(self.actor, obs, deterministic, eps)
        with torch.no_grad():
            logits = self.actor(torch.as_tensor(obs).unsqueeze(0))[0]
        if deterministic:
            return logits.argmax(-1).numpy().astype(np.float64)
        return torch.distributions.Categorical(logits=logits).sample().numpy().astype(np.float64)

    def env_action(self, a: np.ndarray):
        return a.astype(np.int64) if self.discrete else scale_action(a, self.low, self.high)

    def collect(self, n: int, warmup: str | None = None) -> dict:
        """``n`` transitions from the actor, or from the ``warmup`` policy (``random`` or
        ``scripted_<gait>``, checked by TrainConfig)."""
        obs_l, act_l, rew_l, nxt_l, done_l, episodes = [], [], [], [], [], []
        for _ in range(n):
            a = self.policy_action(self.obs) if warmup is None else self._warmup_action(warmup)
            nxt, r, terminated, truncated, info = self.env.step(self.env_action(a))
            nxt = flatten_obs(self.env.observation_space, nxt)
            obs_l.append(self.obs)
            act_l.append(a)
            rew_l.append(r)
            nxt_l.append(nxt)
            done_l.append(float(terminated))    # a failure; a time limit is bootstrapped
            self.ep_return += float(r)
            self.ep_len += 1
            self.obs = nxt
            if terminated or truncated:
                episodes.append({"return": self.ep_return, "length": self.ep_len,
                                 "success": bool(info.get("success", False))})
                self.episode_seed = int(self.rng.integers(2**31))
                self._reset()
        return {"batch": {"obs": np.asarray(obs_l, np.float32), "act": np.asarray(act_l, np.float32),
                          "rew": np.asarray(rew_l, np.float32), "next_obs": np.asarray(nxt_l, np.float32),
                          "done": np.asarray(done_l, np.float32)},
                "episodes": episodes, "version": self.version, "worker": self.worker_id,
                "incarnation": self.incarnation, "node": self.node}

    def identity(self) -> tuple[str, str | None]:
        """This instance's incarnation id (another one after Ray restarts the process) and the
        Ray node it runs on (None outside Ray)."""
        return self.incarnation, self.node

    def selection_returns(self, seeds: list[int]) -> list[float]:
        """Deterministic-actor returns on episodes with these reset seeds: the trainer's selection of
        the actor it keeps (TrainConfig eval_*), not the paper's evaluation (scripts/evaluate.py)."""
        returns = []
        space = self.env.observation_space
        for s in seeds:
            obs = flatten_obs(space, self.env.reset(seed=int(s))[0])
            total, done = 0.0, False
            while not done:
                obs, r, terminated, truncated, _ = self.env.step(self.env_action(self.policy_action(obs, True)))
                obs = flatten_obs(space, obs)
                total += float(r)
                done = terminated or truncated
            returns.append(total)
        self._reset()                                               # back to collecting
        return returns


def shipped_worker(method: str, terrain: str, episode_time: float = 30.0):
    """(worker, env kwargs): a rollout worker with the shipped policy ``method`` in its training
    env on ``terrain`` (field 0 until an episode names its own: learning.episodes.run_episodes).
    The evaluation (cobra_bringup.evaluation) and the wave search over a trained gait
    (learning.wave_search, ``over``) run it."""
    from cobra_local_nav.library import policies_dir
    from cobra_local_nav.policy_files import load_policy
    tensors, manifest = load_policy(policies_dir() / method)
    if manifest["kind"] == "adaptors":             # refused over another library
        from cobra_local_nav.library import adaptor_library
        adaptor_library(manifest)
    kwargs = {k: v for k, v in manifest["env"]["kwargs"].items() if k not in ("terrain", "randomize", "terrain_seed")}
    kwargs.pop("terrain_seeds", None)            # the evaluation names each episode's field
    spec = {"id": manifest["env"]["id"], "kwargs": {**kwargs, "terrain": terrain, "terrain_seed": 0,
                                                    "episode_time": episode_time}}
    worker = RolloutWorker(spec, manifest.get("actor", {"kind": "gaussian", "hidden": manifest["hidden"]}), seed=0)
    worker.set_weights(tensors, 0)
    return worker, kwargs


def deterministic(worker):
    """The worker's actor as a run_episodes policy: its most likely action, in env units."""
    space = worker.env.observation_space
    return lambda env, obs: worker.env_action(worker.policy_action(flatten_obs(space, obs), deterministic=True))
