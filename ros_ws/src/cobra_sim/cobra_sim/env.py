"""Gymnasium environment ``CobraTerrain-v0``: COBRA on a curriculum terrain, joint targets in.

One env step is one control tick (10 ms at the default 100 Hz): the action (11 joint
position targets, rad) goes through the PID of cobra_joint_ctrl, whose efforts are held for
the tick's physics steps. This is the same core (CobraSim + JointPID) that /cobra_sim and
/joint_ctrl run.

Observation: a Dict
    "state":   (21,) float32, the paper's robot state (cobra_sim.mdp, in that order)
    "tactile": (207,) float32, taxel normal forces (N) in taxel-id order (README table).
               It is computed at the tactile rate (50 Hz, every second tick) and held
               in between, as the /tactile topic is.
Reward: r1 + r2 of the paper (cobra_sim.mdp.reward), d = horizontal CoM-goal distance.
Episode: the robot starts straight, at rest, at a random position within ``start_box`` m of
the terrain centre with a random heading; the goal is a random pose ``goal_distance`` m away
(uniform in the range, random bearing and yaw, inside the terrain; a terrain with ``goal:
downhill`` in worlds.yaml puts it within 45 degrees of straight down its tilt: a descent).
- terminated: the robot's CoM left the terrain, or the simulation diverged (it is reset,
  and info["diverged"] is True);
- truncated: ``episode_time`` seconds of simulated time have passed.
Reaching the goal (d < ``goal_tolerance``) does not end the episode: info["success"] turns
True and stays so. Were it terminal, r1 (largest at the goal) would pay more for hovering
just outside the tolerance than for arriving, and a slow approach would out-earn a fast one;
over a fixed time the return is highest for arriving first and staying.
``reset(seed=s)`` is deterministic: the same seed gives the same start, goal and rollout.
``terrain`` may be a list of names: one is drawn per episode (phase 2 and the baselines).
Heightfields: ``terrain_seed`` fixes one seed for every episode; ``terrain_seeds=(lo, hi)``
draws a fresh seed in lo..hi (inclusive) at each reset, after the terrain, so that a policy
trains on many fields of one kind and is judged on others (worlds.yaml ``seeds``: training
and held-out ranges). ``reset(options={"terrain_seed": s})`` asks for field ``s``: the
evaluation pairs methods on the same (terrain seed, reset seed) episodes. Built sims are
kept (the last ``SIM_CACHE`` of them): a new field costs ~35 ms, an episode of 30 s ~2 s.
``randomize`` scales friction and masses per episode (the DR baseline; ``_check_randomize``).
"""

from __future__ import annotations

import logging
import math
from collections import OrderedDict

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from cobra_joint_ctrl.pid import JointPID, load_gains
from cobra_sim import mdp
from cobra_sim.mdp import GOAL_DISTANCE
from cobra_sim.core import CobraSim, SimulationDiverged
from cobra_sim.params import ParamError, load_robot_params
from cobra_sim.tick_kernel import pid_to_ctrl
from cobra_sim.worlds import check_seed, make_terrain

log = logging.getLogger(__name__)


def _check_range(name, value, low, high):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not (low <= value <= high):
        raise ParamError(f"{name}: expected a number in [{low}, {high}], got {value!r}")
    return float(value)


def _check_randomize(spec):
    """Domain randomization: {"friction": (lo, hi), "mass": (lo, hi)}, scale factors drawn
    uniformly at each reset (sliding friction of every geom; every body's mass)."""
    if spec is None:
        return None
    if not isinstance(spec, dict) or set(spec) - {"friction", "mass"}:
        raise ParamError(f"randomize: expected a dict with keys friction and/or mass, got {spec!r}")
    out = {}
    for key, rng in spec.items():
        if not (isinstance(rng, (list, tuple)) and len(rng) == 2):
            raise ParamError(f"randomize.{key}: expected (low, high), got {rng!r}")
        lo = _check_range(f"randomize.{key}[0]", rng[0], 0.05, 10.0)
        out[key] = (lo, _check_range(f"randomize.{key}[1]", rng[1], lo, 10.0))
    return out


SIM_CACHE = 8                # built (world, sim) pairs kept by CobraTerrainEnv


def check_seed_range(seeds, name: str = "terrain_seeds"):
    """None, or an inclusive (lo, hi) range of non-negative integer seeds."""
    if seeds is None:
        return None
    if not (isinstance(seeds, (tuple, list)) and len(seeds) == 2):
        raise ParamError(f"{name}: expected (first, last), an inclusive range of seeds, got {seeds!r}")
    lo, hi = check_seed(seeds[0], f"{name}[0]"), check_seed(seeds[1], f"{name}[1]")
    if hi < lo:
        raise ParamError(f"{name}: expected first <= last, got {seeds!r}")
    return (lo, hi)


class CobraTerrainEnv(gym.Env):
    metadata = {"render_modes": ["rgb_array"], "render_fps": 50}

    def __init__(self, terrain: str = "T1", terrain_seed: int = 0, episode_time: float = 60.0,
                 goal_distance: tuple[float, float] = GOAL_DISTANCE, goal_tolerance: float = 0.3,
                 start_box: float = 4.0, settle_time: float = 0.3, robot_yaml: str | None = None,
                 pid_yaml: str | None = None, render_mode: str | None = None,
                 randomize: dict | None = None, terrain_seeds: tuple[int, int] | None = None):
        names = [terrain] if isinstance(terrain, str) else list(terrain)
        if not names:
            raise ParamError("terrain: expected a name (T1..T8) or a non-empty list of names")
        self.terrain_seed = check_seed(terrain_seed, "terrain_seed")
        self.terrain_seeds = check_seed_range(terrain_seeds)
        self.terrain_names = names
        self.params = load_robot_params(robot_yaml)
        self._built: OrderedDict = OrderedDict()     # (name, seed) -> (world, sim, nominal)
        for name in names:                          # unknown names fail here, not at a reset
            self._select(name, self.terrain_seed if self.terrain_seeds is None else self.terrain_seeds[0])
        self._select(names[0], self.terrain_seed if self.terrain_seeds is None else self.terrain_seeds[0])
        self.randomize = _check_randomize(randomize)
        self.episode_time = _check_range("episode_time", episode_time, 0.01, 1e5)
        if not (isinstance(goal_distance, (tuple, list)) and len(goal_distance) == 2):
            raise ParamError(f"goal_distance: expected (min, max) in metres, got {goal_distance!r}")
        lo = _check_range("goal_distance[0]", goal_distance[0], 0.0, 10.0)
        hi = _check_range("goal_distance[1]", goal_distance[1], lo, 10.0)
        self.goal_distance = (lo, hi)
        self.goal_tolerance = _check_range("goal_tolerance", goal_tolerance, 0.01, 5.0)
        self.start_box = _check_range("start_box", start_box, 0.0, self.world.size[0] - 4.0)
        self.settle_time = _check_range("settle_time", settle_time, 0.0, 10.0)
        if render_mode not in (None, "rgb_array"):
            raise ParamError(f"render_mode: expected None or 'rgb_array', got {render_mode!r}")
        self.render_mode = render_mode

        n = self.sim.n_joints
        self.pid = JointPID(n, load_gains(n, pid_yaml))
        limit = self.params.robot["joint_range"]
        self.joint_limit = limit
        self.action_space = spaces.Box(-limit, limit, shape=(n,), dtype=np.float32)
        n_tax = self.sim.layout.n_taxels
        self.observation_space = spaces.Dict({
            "state": spaces.Box(-np.inf, np.inf, shape=(mdp.STATE_DIM,), dtype=np.float32),
            "tactile": spaces.Box(0.0, np.inf, shape=(n_tax,), dtype=np.float32),
        })
        self.tactile_every = self.sim.tactile_every
        self.dt = self.sim.control_dt
        self._renderer = None
        self._renderer_model = None
        self.goal_pos = np.zeros(3)
        self.goal_quat = np.array([1.0, 0, 0, 0])
        self._tactile = np.zeros(n_tax)
        self._scratch = np.zeros((2, n))              # pid_to_ctrl's: zero target velocity, clamped targets
        self._ticks = 0
        self._d_prev = 0.0
        self._episode_start = 0.0
        self._reached = False

    def _select(self, name: str, seed: int) -> None:
        """Make terrain ``name`` with heightfield ``seed`` the current world (built once, kept
        among the last SIM_CACHE)."""
        key = (name, check_seed(seed, "terrain_seed"))
        if key not in self._built:
            world = make_terrain(name, key[1])
            sim = CobraSim(world, self.params)
            self._built[key] = (world, sim, (sim.model.geom_friction[:, 0].copy(), sim.model.body_mass.copy()))
            while len(self._built) > max(SIM_CACHE, len(self.terrain_names)):
                self._built.popitem(last=False)
        self._built.move_to_end(key)
        self.world, self.sim, self._nominal = self._built[key]
        self.terrain = name

    # ---------------------------------------------------------------- core loop pieces
    def advance(self, targets: np.ndarray) -> bool:
        """One control tick with joint ``targets`` through the PID; False if it diverged."""
        sim = self.sim
        targets = np.asarray(targets, dtype=float)
        if targets.shape != (sim.n_joints,):
            raise ValueError(f"targets: expected {sim.n_joints} values, got shape {targets.shape}")
        pid_to_ctrl(self.pid, sim, targets, self.joint_limit, self._scratch)    # PID and servo clamp, compiled
        try:
            sim.step_ctrl()
        except SimulationDiverged:
            self.pid.reset(sim.joint_positions())
            return False
        self._ticks += 1
        if self._ticks % self.tactile_every == 0:
            self._tactile = sim.tactile()
        return True

    def run_ticks(self, targets, ticks: int, d_prev: float, on_tick=None):
        """One policy step of the wrappers: ``ticks`` control ticks with ``targets()`` as each
        tick's joint targets, ``on_tick(k)`` after tick k; it stops early at a divergence or the
        episode's end. Returns (r1 + r2 since ``d_prev``, d, terminated, truncated, info)."""
        ok = True
        for k in range(ticks):
            ok = self.advance(targets())
            if on_tick is not None:
                on_tick(k)
            if not ok:
                break
            _, terminated, truncated, _ = self.episode_status(False)
            if terminated or truncated:
                break
        d, terminated, truncated, info = self.episode_status(diverged=not ok)
        r1, r2 = mdp.reward(d_prev, d)
        info.update(r1=r1, r2=r2)
        return r1 + r2, d, terminated, truncated, info

    def distance(self) -> float:
        return mdp.goal_distance(self.sim.com(), self.goal_pos)

    def observe(self, frame: tuple | None = None) -> dict:
        """The observation; ``frame`` is sim.robot_frame() when the caller has it already."""
        sim = self.sim
        x, y, z, yaw = sim.robot_frame() if frame is None else frame
        state = mdp.robot_state_at(sim.q_view, sim.imu_quat_view, x, y, z, yaw, self.goal_pos, self.goal_quat)
        return {"state": state, "tactile": self._tactile.astype(np.float32)}

    def episode_status(self, diverged: bool, frame: tuple | None = None):
        """(distance, terminated, truncated, info) for the current state."""
        x, y = (self.sim.robot_frame() if frame is None else frame)[:2]
        d = mdp.goal_distance((x, y), self.goal_pos)
        self._reached = self._reached or d < self.goal_tolerance
        left = not self.world.contains(x, y, margin=0.3)
        elapsed = self.sim.time - self._episode_start
        truncated = elapsed >= self.episode_time - 1e-9
        info = {"distance": d, "success": bool(self._reached), "diverged": bool(diverged),
                "left_terrain": bool(left), "time": elapsed}
        return d, bool(left or diverged), bool(truncated), info

    # ---------------------------------------------------------------- gymnasium API
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        rng = self.np_random
        name = self.terrain_names[0]
        if len(self.terrain_names) > 1:         # a list of terrains: one drawn per episode
            name = self.terrain_names[int(rng.integers(len(self.terrain_names)))]
        if options and options.get("terrain_seed") is not None:     # the evaluation's pairing
            seed = options["terrain_seed"]
        elif self.terrain_seeds is not None:    # a fresh heightfield per episode
            seed = int(rng.integers(self.terrain_seeds[0], self.terrain_seeds[1] + 1))
        else:
            seed = self.terrain_seed
        self._select(name, seed)
        if self.randomize:                      # domain randomization: scale friction and link masses
            friction, mass = self._nominal
            f = rng.uniform(*self.randomize.get("friction", (1.0, 1.0)))
            m = rng.uniform(*self.randomize.get("mass", (1.0, 1.0)))
            self.sim.model.geom_friction[:, 0] = friction * f
            self.sim.model.body_mass[:] = mass * m
        cx, cy = self.world.center
        half = self.start_box / 2
        for _ in range(1000):
            x, y = cx + rng.uniform(-half, half), cy + rng.uniform(-half, half)
            bearing = rng.uniform(-math.pi, math.pi)
            if self.world.meta.get("goal") == "downhill":     # a descent: the goal lies down the tilt
                bearing = self.world.meta["tilt_direction"] + math.pi + bearing / 4
            dist = rng.uniform(*self.goal_distance)
            gx, gy = x + dist * math.cos(bearing), y + dist * math.sin(bearing)
            if self.world.contains(gx, gy, margin=1.5):
                break
        yaw = rng.uniform(-math.pi, math.pi)
        self.goal_pos = np.array([gx, gy, float(self.world.height_at(gx, gy))])
        self.goal_quat = mdp.yaw_quat(rng.uniform(-math.pi, math.pi))
        self.sim.reset(x, y, yaw)
        self.pid.reset(self.sim.joint_positions())
        self._ticks = 0
        straight = np.zeros(self.sim.n_joints)
        for _ in range(int(round(self.settle_time / self.dt))):
            self.advance(straight)
        self._tactile = self.sim.tactile()
        self._episode_start = self.sim.time
        self._reached = False
        self._d_prev = self.distance()
        return self.observe(), {"distance": self._d_prev, "goal": self.goal_pos.copy(), "terrain": self.terrain,
                                "terrain_seed": self.world.seed}

    def step(self, action):
        ok = self.advance(np.asarray(action, dtype=float))
        frame = self.sim.robot_frame()
        d, terminated, truncated, info = self.episode_status(not ok, frame)
        r1, r2 = mdp.reward(self._d_prev, d)
        self._d_prev = d
        info.update(r1=r1, r2=r2)
        return self.observe(frame), r1 + r2, terminated, truncated, info

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        if self._renderer is not None and self._renderer_model is not self.sim.model:
            self._renderer.close()                  # another heightfield: another model
            self._renderer = None
        if self._renderer is None:
            self._renderer = make_renderer(self.sim.model)
            self._renderer_model = self.sim.model
        cam = tracking_camera(self.sim)
        self._renderer.update_scene(self.sim.data, camera=cam)
        return self._renderer.render()

    def close(self):
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None


def make_renderer(model, width: int = 640, height: int = 480):
    """An offscreen mujoco.Renderer, or RuntimeError saying how to get one."""
    import mujoco
    try:
        return mujoco.Renderer(model, height=height, width=width)
    except Exception as exc:  # no OpenGL context on this machine
        raise RuntimeError(
            f"offscreen rendering is not available ({exc}). Install an OpenGL backend, e.g. "
            "'apt-get install libosmesa6' and set MUJOCO_GL=osmesa, or use MUJOCO_GL=egl "
            "with a GPU driver") from None


def tracking_camera(sim: CobraSim):
    import mujoco
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.lookat[:] = sim.com()
    cam.distance, cam.elevation, cam.azimuth = 3.0, -35.0, 135.0
    return cam


class JointTargetsEnv(gym.Wrapper):
    """``CobraJoint-v0``, the RJ baseline's env: the action is the 11 joint targets (rad),
    held for ``policy_dt`` (0.1 s: 10 control ticks); the observation is the 21-D state.
    Reward r1 + r2 between policy steps, episodes as CobraTerrain-v0's."""

    def __init__(self, env: CobraTerrainEnv, policy_dt: float = 0.1):
        super().__init__(env)
        self.base = env.unwrapped
        self.ticks_per_step = max(1, int(round(_check_range("policy_dt", policy_dt, 0.01, 10.0) / self.base.dt)))
        self.observation_space = env.observation_space["state"]

    def reset(self, *, seed=None, options=None):
        obs, info = self.env.reset(seed=seed, options=options)
        self._d_prev = info["distance"]
        return obs["state"], info

    def step(self, action):
        targets = np.asarray(action, dtype=float)
        r, self._d_prev, terminated, truncated, info = self.base.run_ticks(
            lambda: targets, self.ticks_per_step, self._d_prev)
        return self.base.observe()["state"], r, terminated, truncated, info


def make_joint_env(policy_dt: float = 0.1, **terrain_kwargs) -> JointTargetsEnv:
    return JointTargetsEnv(CobraTerrainEnv(**terrain_kwargs), policy_dt)


if "CobraTerrain-v0" not in gym.registry:
    gym.register(id="CobraTerrain-v0", entry_point="cobra_sim.env:CobraTerrainEnv")
if "CobraJoint-v0" not in gym.registry:
    gym.register(id="CobraJoint-v0", entry_point="cobra_sim.env:make_joint_env")
