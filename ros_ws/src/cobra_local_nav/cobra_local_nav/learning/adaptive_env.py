"""``CobraAdaptive-v0``: phase 2 of the paper (section 3.3, Fig. 5b), the tactile Adaptors'
environment.

The gait library M1..M6 (cobra_local_nav.library, frozen) runs every policy step: each gait
actor turns the 21-D robot state into the inputs of its own CPG, and the m CPGs run side by
side at the control tick (cpg.CPGBank). The action chooses, for every joint j, which gait's
channel j drives it:
- ``mixing="onehot"`` (the paper's): MultiDiscrete([m] * n), joint j follows gait a_j;
- ``mixing="softmax"`` (the ablation the paper reports as failing): Box(-5, 5, (n * m,))
  logits w, and joint j follows sum_i softmax(w_j)_i x_ij, a weighted mixture of gaits.
``phase`` (cpg.CPGBank): ``independent``, the m CPGs' own phases (the paper's m modules,
and the shipped Adaptors'), or ``shared``, one phase per joint and one frequency for the
body, each joint with its own gait's lags (with softmax, the mixture's), so that joints on
different gaits still form one travelling wave (README "Learning", section "Phase 2", has what it changed).
Observation: {"state": (21,), "tactile": (history, 207)}: the last ``history_time`` (1 s)
of taxels sampled at ``history_rate`` (10 Hz: 10 frames), oldest first. (The skin runs at
50 Hz; 10 Hz keeps a replay of 10^5 transitions in memory.) With ``tactile_force``, also
"tactile_force": (history, n_links, 3), each frame's resultant contact force on each link in
the odom frame (N), what the skin says of the ground's slope under it (cobra_local_nav.contact,
from the same frames' taxel forces and positions). The env keeps that history either way
(``link_force_history``: the skin-reading tilt switch reads it).
Reward: r1 + r2 as in phase 1; one step is one policy step (0.5 s).
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from cobra_local_nav.contact import LinkForces
from cobra_local_nav.cpg import CPGBank
from cobra_local_nav.learning.cpg_env import TactileHistory
from cobra_local_nav.gaits import cpg_config
from cobra_local_nav.library import LIBRARY, GaitLibrary, load_library
from cobra_sim import mdp
from cobra_sim.env import CobraTerrainEnv


class CobraAdaptiveEnv(gym.Wrapper):
    def __init__(self, env: CobraTerrainEnv, library=None, policy_dt: float = 0.5,
                 history_time: float = 1.0, history_rate: float = 10.0, mixing: str = "onehot",
                 phase: str = "independent", tactile_force: bool = False):
        super().__init__(env)
        base: CobraTerrainEnv = env.unwrapped
        self.base = base
        self.n = base.sim.n_joints
        if mixing not in ("onehot", "softmax"):
            raise ValueError(f"mixing: expected 'onehot' or 'softmax', got {mixing!r}")
        if not 0.5 <= history_rate <= 1.0 / base.dt:
            raise ValueError(f"history_rate: expected 0.5..{1.0 / base.dt:g} Hz, got {history_rate!r}")
        self.library = load_library() if library is None else list(library)
        self.gaits = GaitLibrary(self.library)
        self.m = len(self.library)
        self.mixing = mixing
        self.ticks_per_step = max(1, int(round(policy_dt / base.dt)))
        self.policy_dt = self.ticks_per_step * base.dt
        self.frame_ticks = max(1, int(round(1.0 / (history_rate * base.dt))))
        self.history = max(1, int(round(history_time * history_rate)))
        cfg = cpg_config()
        self.bank = CPGBank(self.m, self.n, a=cfg["a"], mu=cfg["mu"], dt=base.dt, phase=phase)
        n_tax = base.sim.layout.n_taxels
        layout = base.sim.skin.layout
        self.link_forces = LinkForces(layout.ring, layout.link, base.sim.n_joints + 1)
        self.n_links = self.link_forces.n_links
        self.frames_per_step = max(1, int(round(self.policy_dt / (self.frame_ticks * base.dt))))
        self.tactile_force = bool(tactile_force)
        parts = {"state": spaces.Box(-np.inf, np.inf, shape=(mdp.STATE_DIM,), dtype=np.float32),
                 "tactile": spaces.Box(0.0, np.inf, shape=(self.history, n_tax), dtype=np.float32)}
        if self.tactile_force:             # (sorted after "tactile": the flat layout keeps state, taxels first)
            parts["tactile_force"] = spaces.Box(-np.inf, np.inf, shape=(self.history, self.n_links, 3), dtype=np.float32)
        self.observation_space = spaces.Dict(parts)
        self.action_space = (spaces.MultiDiscrete([self.m] * self.n) if mixing == "onehot" else
                             spaces.Box(-5.0, 5.0, shape=(self.n * self.m,), dtype=np.float32))
        self.tactile = TactileHistory(self.history, n_tax)
        self.forces = TactileHistory(self.history, self.n_links * 3)
        self._started = False
        self.last_selection = np.zeros(self.n, dtype=np.int64)

    def _obs(self, inner: dict) -> dict:
        obs = {"state": inner["state"], "tactile": self.tactile.read()}
        if self.tactile_force:
            obs["tactile_force"] = self.link_force_history()
        return obs

    def link_force_history(self) -> np.ndarray:
        """(history, n_links, 3) the frames' resultant contact forces per link (N, odom frame), oldest first."""
        return self.forces.read().reshape(self.history, self.n_links, 3)

    def _forces_now(self, tactile) -> np.ndarray:
        """(n_links * 3,) the links' resultant contact forces of ``tactile`` at the taxels' positions now."""
        return self.link_forces(self.base.sim.taxel_positions(), tactile).ravel()

    def _frame(self) -> None:
        self.tactile.push(self.base._tactile)
        self.forces.push(self._forces_now(self.base._tactile))

    def reset(self, *, seed=None, options=None):
        inner, info = self.env.reset(seed=seed, options=options)
        self.tactile.fill(inner["tactile"])
        self.forces.fill(self._forces_now(inner["tactile"]))
        self._started = False
        self._d_prev = info["distance"]
        self.gaits.reset()                 # a steered gait's direction is learnt afresh
        return self._obs(inner), info

    def library_inputs(self, state: np.ndarray):
        """The m gaits' CPG inputs for one 21-D state: R, omega, delta (m, n), theta (m, n-1)
        (a residual gait's base steers by the robot's pose and the goal as well; library.GaitLibrary)."""
        x, y, _, yaw = self.base.sim.robot_frame()
        return self.gaits.inputs(state, (x, y, yaw, *self.base.goal_pos[:2]))

    def weights(self, action) -> np.ndarray:
        """(m, n) weights of each gait's channel j in joint j's target."""
        if self.mixing == "onehot":
            sel = np.asarray(action, dtype=np.int64).reshape(self.n)
            if sel.min() < 0 or sel.max() >= self.m:
                raise ValueError(f"action: gait indices must lie in 0..{self.m - 1}, got {sel.tolist()}")
            self.last_selection = sel
            return CPGBank.one_hot(sel, self.m)
        logits = np.clip(np.asarray(action, dtype=float).reshape(self.n, self.m), -5.0, 5.0)
        e = np.exp(logits - logits.max(axis=1, keepdims=True))
        w = (e / e.sum(axis=1, keepdims=True)).T
        self.last_selection = w.argmax(axis=0)
        return w

    def step(self, action):
        w = self.weights(action)
        self.bank.set_inputs(*self.library_inputs(self.base.observe()["state"]))
        self.gaits.followed(self.last_selection)          # who drives until the next step
        if not self._started:              # first inputs of the episode: start at their equilibrium
            self.bank.reset(w)
            self._started = True
        def push(tick: int) -> None:
            if (tick + 1) % self.frame_ticks == 0:
                self._frame()
        r, self._d_prev, terminated, truncated, info = self.base.run_ticks(
            lambda: (w * self.bank.step(weights=w)).sum(axis=0), self.ticks_per_step, self._d_prev, push)
        info["selection"] = self.last_selection.copy()
        return self._obs(self.base.observe()), r, terminated, truncated, info


def make_adaptive_env(library_dir: str | None = None, library: tuple = LIBRARY, policy_dt: float = 0.5,
                      history_time: float = 1.0, history_rate: float = 10.0, mixing: str = "onehot",
                      phase: str = "independent", tactile_force: bool = False, **terrain_kwargs) -> CobraAdaptiveEnv:
    """Entry point of CobraAdaptive-v0: the library ``library`` from ``library_dir`` (default:
    the shipped policies folder) over CobraTerrainEnv(**terrain_kwargs)."""
    lib = load_library(library, library_dir)
    return CobraAdaptiveEnv(CobraTerrainEnv(**terrain_kwargs), lib, policy_dt, history_time, history_rate,
                            mixing, phase, tactile_force)
