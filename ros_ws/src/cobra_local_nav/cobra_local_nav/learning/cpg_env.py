"""``CobraCPG-v0``: CobraTerrain-v0 driven through the CPG, with the paper's CPG inputs as action.

Action (43,) = [R (11), omega (11), theta (10), delta (11)], boxed in the ranges below. The
ranges follow the public re-implementation of the sister paper (BRIEF §2), whose omega in
[-0.1, 0.1] was in radians per 20 ms CPG step: here omega is in rad/s, so +/- 5 rad/s.
    R     in [0, 1.5] rad       amplitude
    omega in [-5, 5] rad/s      frequency
    theta in [-pi, pi] rad      phase lag between neighbouring joints
    delta in [-0.1, 0.1] rad    offset
``action="wave"`` instead takes the 6 parameters of a travelling wave, [R_yaw, R_pitch,
kappa, psi, omega, delta] in the ranges of cobra_local_nav.gaits.FIELDS, and expands them
into the 43 inputs (gaits.wave_inputs): the family the scripted gaits of Fig. 2 belong to.
It is not the paper's action; README "Learning" says why it is there.
``action="residual"`` takes 7 numbers in [-1, 1]: a correction of ``base_gait`` steered toward
the goal (cobra_local_nav.residual: base(s) + lambda * a, and a yaw-only offset); the
observation is then the 21-D state and the base's direction sign and moving flag (23-D; no
touch). At a = 0 the robot runs the steered scripted gait exactly.
One step is one policy step (0.5 s): the inputs are held while the CPG is integrated at the
control tick and its output x drives the PID targets.
Observation: {"state": (21,), "tactile": (history, 207)} with the last ``history_time``
seconds (1 s, 50 frames at 50 Hz) of taxels, oldest first; ``tactile=False`` gives the
21-D state alone (phase 1 of the paper, no touch).
Reward: r1 + r2 of the paper between consecutive policy steps.
"""

from __future__ import annotations

import numpy as np
import gymnasium as gym
from gymnasium import spaces

from cobra_local_nav.cpg import CPG, action_bounds, split_action
from cobra_local_nav.gaits import FIELDS, cpg_config, wave_inputs
from cobra_sim import mdp
from cobra_sim.env import CobraTerrainEnv


class TactileHistory:
    """The last ``frames`` taxel frames, oldest first (a ring, copied out on read)."""

    def __init__(self, frames: int, n_taxels: int):
        self.frames = np.zeros((frames, n_taxels), np.float32)

    def fill(self, frame) -> None:
        self.frames[:] = frame

    def push(self, frame) -> None:
        self.frames = np.roll(self.frames, -1, axis=0)
        self.frames[-1] = frame

    def read(self) -> np.ndarray:
        return self.frames.copy()


class CobraCPGEnv(gym.Wrapper):
    def __init__(self, env: CobraTerrainEnv, policy_dt: float = 0.5, history_time: float = 1.0,
                 tactile: bool = True, action: str = "full", base_gait: str = "sidewinding",
                 residual_scale: float = 0.25, yaw_offset: float = 0.1, base_offset=None):
        super().__init__(env)
        base: CobraTerrainEnv = env.unwrapped
        self.base = base
        self.n = base.sim.n_joints
        self.ticks_per_step = max(1, int(round(policy_dt / base.dt)))
        self.policy_dt = self.ticks_per_step * base.dt
        cfg = cpg_config()
        self.cpg = CPG(self.n, a=cfg["a"], mu=cfg["mu"], dt=base.dt)
        if action not in ("full", "wave", "residual"):
            raise ValueError(f"action: expected 'full', 'wave' or 'residual', got {action!r}")
        if action == "residual" and tactile:
            raise ValueError("action 'residual' observes the state and the base (tactile: false)")
        self.action_kind = action
        self.full_low, self.full_high = action_bounds(self.n)
        self.residual = None
        if action == "residual":
            from cobra_local_nav.residual import RESIDUAL_DIM, ResidualWave
            self.residual = ResidualWave(base_gait, residual_scale, yaw_offset, self.n,
                                         bool(base.params.joint_is_yaw()[0]), base_offset)
            low, high = -np.ones(RESIDUAL_DIM), np.ones(RESIDUAL_DIM)
        elif action == "full":
            low, high = self.full_low, self.full_high
        else:
            low, high = np.array([lo for lo, _ in FIELDS.values()]), np.array([hi for _, hi in FIELDS.values()])
        self.action_space = spaces.Box(low.astype(np.float32), high.astype(np.float32))
        # where omega (the direction of travel) sits in the action: its range is symmetric
        self.omega_slice = {"full": slice(self.n, 2 * self.n), "wave": slice(4, 5), "residual": slice(4, 5)}[action]
        self.with_tactile = tactile
        tactile_dt = base.dt * base.tactile_every
        self.history = max(1, int(round(history_time / tactile_dt)))
        from cobra_local_nav.residual import FEATURES
        extra = FEATURES if self.residual is not None else 0
        state = spaces.Box(-np.inf, np.inf, shape=(mdp.STATE_DIM + extra,), dtype=np.float32)
        n_tax = base.sim.layout.n_taxels
        self.observation_space = spaces.Dict({
            "state": state,
            "tactile": spaces.Box(0.0, np.inf, shape=(self.history, n_tax), dtype=np.float32),
        }) if tactile else state
        self.tactile = TactileHistory(self.history, n_tax)
        self._started = False

    def _obs(self, inner: dict):
        if self.residual is not None:
            # the base of the coming step, from this pose (the steering's evidence updated)
            x, y, _, yaw = self.base.sim.robot_frame()
            self._base_wave = self.residual.base(x, y, yaw, *self.base.goal_pos[:2])
            return np.concatenate([inner["state"], self.residual.features()]).astype(np.float32)
        if not self.with_tactile:
            return inner["state"]
        return {"state": inner["state"], "tactile": self.tactile.read()}

    def _push_frame(self, tick: int) -> None:
        if (tick + 1) % self.base.tactile_every == 0:
            self.tactile.push(self.base._tactile)

    def reset(self, *, seed=None, options=None):
        inner, info = self.env.reset(seed=seed, options=options)
        self.tactile.fill(inner["tactile"])
        self._started = False
        self.cpg.reset()
        self._d_prev = info["distance"]
        if self.residual is not None:
            self.residual.reset()             # before _obs, which takes the first step's base
        return self._obs(inner), info

    def step(self, action):
        action = np.clip(action, self.action_space.low, self.action_space.high)
        if self.action_kind == "wave":
            action = np.concatenate(wave_inputs(*action, n=self.n))
        elif self.action_kind == "residual":
            # float32, as the scripted policies answer: the same base gives the same episode
            action = np.concatenate(self.residual.inputs(self._base_wave, action)).astype(np.float32)
        R, omega, theta, delta = split_action(np.clip(action, self.full_low, self.full_high), self.n)
        self.cpg.set_inputs(R, omega, theta, delta)
        if not self._started:          # first inputs of the episode: start at their equilibrium
            self.cpg.reset()
            self._started = True
        r, self._d_prev, terminated, truncated, info = self.base.run_ticks(
            self.cpg.step, self.ticks_per_step, self._d_prev, self._push_frame)
        return self._obs(self.base.observe()), r, terminated, truncated, info


def make_cpg_env(policy_dt: float = 0.5, history_time: float = 1.0, tactile: bool = True,
                 action: str = "full", base_gait: str = "sidewinding", residual_scale: float = 0.25,
                 yaw_offset: float = 0.1, base_offset=None, **terrain_kwargs) -> CobraCPGEnv:
    """Entry point of CobraCPG-v0: CobraTerrainEnv(**terrain_kwargs) wrapped."""
    return CobraCPGEnv(CobraTerrainEnv(**terrain_kwargs), policy_dt, history_time, tactile, action,
                       base_gait, residual_scale, yaw_offset, base_offset)
