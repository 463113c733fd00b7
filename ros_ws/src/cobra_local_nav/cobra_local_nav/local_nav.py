"""/local_nav's logic without ROS: what local_nav_node.py wraps, and what the in-process cave
evaluation (cobra_bringup.evaluation.caves) drives, so both run the same code.

Every policy step (``policy_period``, 0.5 s of sim time, or the policy's own ``period``: rj's
0.1 s) the policy (cobra_local_nav.policy_registry) decides the CPG inputs of one or more gaits from
a NavObservation; every control tick the CPG bank (one CPG per gait: six for the Adaptors,
one otherwise) is integrated, and joint j follows channel j of the gait chosen for it (paper
Fig. 5b), clipped to the joint range; the bank's phases are independent or shared as the
policy was trained (its ``phase``; cpg.CPGBank). A policy that answers joint targets (rj)
has them held until its next step instead.

The schedule is the core's too (``put_*`` hand it the validated inputs by stamp, ``update()``
answers every tick that is complete, oldest first, or says what the next one waits for):
- a control tick t is a /joint_states stamp; its answer is the joint targets stamped t;
- lockstep: a policy tick waits for the /odom and /waypoint stamped t (and, for a policy that
  reads them, the IMU and taxels stamped t), every other tick with an /odom for the planner's
  /waypoint of it, and a tick for the one before it when that one has not come (lost on the
  way), so that the run is the same whatever order the inputs arrive in;
- free running: a policy step with an input missing or older than ``input_timeout`` stops the
  gait and holds the posture measured then, until a policy step has them all again.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cobra_common.contract import N_JOINTS, N_TAXELS
from cobra_local_nav.cpg import CPGBank
from cobra_local_nav.gaits import cpg_config
from cobra_local_nav.observation import NavObservation
from cobra_local_nav.policy_registry import Decision, SteeredPreset, make_policy

N = N_JOINTS
TACTILE_FRAMES = 50       # the taxel frames a policy step reads: the last 1 s at 50 Hz
STORE_DEPTH = 64          # stamps kept per input


@dataclass
class Answer:
    """The joint targets of tick ``ns``; at a policy tick also the gait selection (else None),
    the policy swap it made (``swapped``: (from, to), else None) and, free running, the inputs
    it lacked (``holding``: the posture is held; at other ticks empty)."""
    ns: int
    targets: np.ndarray
    selection: np.ndarray | None = None
    swapped: tuple[str, str] | None = None
    holding: tuple[str, ...] = ()


@dataclass
class Wait:
    """Lockstep: the next tick waits for ``what`` (names and stamp); ``policy_step``: it is a policy tick."""
    what: str
    policy_step: bool = False


class LocalNav:
    def __init__(self, policy: str = "scripted_sidewinding", joint_range: float = 1.5708, dt: float = 0.01,
                 policy_period: float = 0.5, lockstep: bool = True, input_timeout: float = 1.0):
        self.policy_name, self.policy = policy, make_policy(policy)     # PolicyError: why not
        self.pending = None
        self.limit, self.dt, self.policy_period = float(joint_range), float(dt), float(policy_period)
        self.lockstep, self.input_timeout = bool(lockstep), float(input_timeout)
        self.inputs: dict[str, dict[int, object]] = {k: {} for k in ("states", "odom", "waypoint", "imu", "tactile")}
        self.last_tick = -1                   # the last tick answered
        self.tick_ns: int | None = None       # the smallest step between the ticks answered so far
        self.hold_posture: np.ndarray | None = None
        self.cfg = cpg_config()
        self.cpg: CPGBank | None = None
        self.targets: np.ndarray | None = None
        self.rows = np.zeros(N, np.int64)
        self.weights: np.ndarray | None = None
        self.selection = np.zeros(N, np.uint8)
        self.started = False                  # the policy has decided once: there is a gait to follow

    @property
    def period_ns(self) -> int:
        """The running policy's step (ns of sim time)."""
        return int(round(getattr(self.policy, "period", self.policy_period) * 1e9))

    def due(self, ns: int) -> bool:
        """Whether sim time ``ns`` is a policy tick (the first tick always is)."""
        return not self.started or ns % self.period_ns == 0

    @property
    def next_policy(self):
        """The policy that decides at the next policy step (a pending swap's, else the running one)."""
        return self.pending[1] if self.pending is not None else self.policy

    @property
    def touch(self) -> bool:
        """Whether the next policy step reads the taxels (the Adaptors, tac)."""
        return bool(getattr(self.next_policy, "touch", False))

    @property
    def reads_state(self) -> bool:
        """Whether the next policy step reads the robot state (joints, IMU): the learned ones."""
        return not isinstance(self.next_policy, SteeredPreset)

    def swap(self, name: str) -> None:
        """Swap to the policy ``name`` at the next policy step; PolicyError (and the running
        policy kept) if it cannot be loaded."""
        self.pending = (name, make_policy(name))

    def policy_step(self, obs: NavObservation) -> Decision:
        """Ask the policy for new CPG inputs (after a pending swap)."""
        if self.pending is not None:
            (self.policy_name, self.policy), self.pending = self.pending, None
        d = self.policy.decide(obs)
        self.selection, self.started = np.asarray(d.gait_selection, np.uint8), True
        if d.targets is not None:             # joint targets in place of the CPG
            self.targets, self.cpg = np.asarray(d.targets, float), None
            return d
        self.targets = None
        R, omega, theta, delta = (np.atleast_2d(v) for v in (d.R, d.omega, d.theta, d.delta))
        self.rows = np.zeros(N, np.int64) if d.rows is None else np.asarray(d.rows, np.int64)
        self.weights = CPGBank.one_hot(self.rows, len(R))
        phase = getattr(self.policy, "phase", "independent")
        if self.cpg is None or (self.cpg.m, self.cpg.phase) != (len(R), phase):
            # the first step, or a swap to another number of gaits or another bank
            self.cpg = CPGBank(len(R), N, a=self.cfg["a"], mu=self.cfg["mu"], dt=self.dt, phase=phase)
            self.cpg.set_inputs(R, omega, theta, delta)
            self.cpg.reset(self.weights)
        else:
            self.cpg.set_inputs(R, omega, theta, delta)
        return d

    def tick(self, dt: float | None = None) -> np.ndarray:
        """The joint targets (rad) after integrating the CPGs by ``dt`` (s; default the
        control tick): channel j of joint j's gait, or the policy's held targets, clipped to
        the joint range."""
        x = self.targets if self.targets is not None else CPGBank.select(self.cpg.step(dt, self.weights), self.rows)
        return np.clip(x, -self.limit, self.limit)

    # ------------------------------------------------------------------ the schedule
    def put(self, topic: str, ns: int, value) -> None:
        """An input stamped ``ns``: ``states`` (joint positions), ``odom`` ((x, y, z, yaw)),
        ``waypoint`` ((x, y, yaw)), ``imu`` (orientation w, x, y, z) or ``tactile`` ((207,) forces,
        or (207, 4) x, y, z (odom frame) and force of each taxel: /tactile's points).
        The first value of a stamp is kept (the same stamp again is a re-published tick); the
        last STORE_DEPTH stamps of each input are."""
        store = self.inputs[topic]
        if ns in store or (topic == "states" and ns <= self.last_tick):
            return
        store[ns] = value
        while len(store) > STORE_DEPTH:
            del store[min(store)]

    def comes_again(self, ns: int) -> bool:
        """Lockstep: whether the /joint_states tick ``ns`` came before (the sim re-publishes a tick
        nobody answered: answers were lost, and the node sends them again as they were)."""
        return self.lockstep and (ns == self.last_tick or (ns > self.last_tick and ns in self.inputs["states"]))

    def update(self) -> tuple[list[Answer], Wait | None]:
        """Answer every complete tick, oldest first: (the answers, what the next tick waits for
        or None)."""
        answers: list[Answer] = []
        while True:
            pending = sorted(k for k in self.inputs["states"] if k > self.last_tick)
            if not pending:
                return answers, None
            ns = pending[0]
            wait = self._missing_tick(ns)
            out = self._answer(ns) if wait is None else wait
            if isinstance(out, Wait):
                return answers, out
            answers.append(out)

    def _missing_tick(self, ns: int) -> Wait | None:
        """Lockstep: a tick between the last one answered and ``ns`` has not come. Answering ``ns``
        first would integrate the CPG over two ticks at once, and the run would depend on the loss."""
        if not self.lockstep or self.last_tick < 0 or self.tick_ns is None or ns - self.last_tick <= self.tick_ns:
            return None
        return Wait(f"/joint_states stamped t={(self.last_tick + self.tick_ns) / 1e9:.2f} s")

    def _answer(self, ns: int) -> Answer | Wait:
        selection = swapped = None
        holding: tuple[str, ...] = ()
        odom_waiting = self.inputs["odom"].get(ns) is not None and self.inputs["waypoint"].get(ns) is None
        if self.due(ns):
            odom, waypoint = self._inputs_for(ns)
            missing = self._missing_inputs(ns, odom, waypoint)
            if missing and self.lockstep:
                return Wait(f"{' and '.join(missing)} stamped t={ns / 1e9:.2f} s", policy_step=True)
            if missing:                          # free running: stop the gait, hold the posture
                if self.hold_posture is None:
                    self.hold_posture = np.array(self.inputs["states"][ns], float)
                holding = tuple(missing)
            else:
                self.hold_posture = None
                if self.pending is not None:
                    swapped = (self.policy_name, self.pending[0])
                selection = self.policy_step(self.observation(ns, odom, waypoint)).gait_selection
        elif self.lockstep and self.started and odom_waiting:
            # An odom tick between policy steps: wait for the planner's answer to it too. Its route
            # moves on with every /odom, so it must have seen each one, lost or not, for the
            # waypoint of the next policy step to be the same.
            return Wait(f"/waypoint stamped t={ns / 1e9:.2f} s")
        if self.hold_posture is not None:
            x = self.hold_posture
        else:
            # Integrate with the step the CPG is really advanced by: the stamps' difference.
            x = self.tick((ns - self.last_tick) / 1e9 if self.last_tick >= 0 else None)
        if self.last_tick >= 0:
            self.tick_ns = ns - self.last_tick if self.tick_ns is None else min(self.tick_ns, ns - self.last_tick)
        self.last_tick = ns
        oldest = ns - int(round(self.policy_period * 1e9))
        for topic in ("states", "odom", "waypoint"):
            for old in [k for k in self.inputs[topic] if k < oldest]:
                del self.inputs[topic][old]
        return Answer(ns, x, None if selection is None else np.asarray(selection, np.uint8), swapped, holding)

    def _stamped(self, topic: str, ns: int):
        """Lockstep: the input stamped t, or, when one stamped later is in, the earliest of those
        (the planner answers every /odom in order, so a later /waypoint means that the one of t
        is lost for good: a /planner started again)."""
        store = self.inputs[topic]
        if ns in store:
            return store[ns]
        later = [k for k in store if k > ns]
        if later:
            return store[min(later)]
        if not self.started and store:
            # The first policy step, at a tick that need not be a policy tick (the node was
            # started again mid-run): the newest before t, which the sim re-publishes.
            return store[max(store)]
        return None

    def _has(self, topic: str, ns: int) -> bool:
        """Lockstep: whether the IMU or taxels of a policy step at ``ns`` are in: those stamped t,
        or, at the first policy step of a node started again mid-run, any. That step falls on
        whatever tick the node first sees (the sim re-sends the tick before the one it waits on,
        and that one), which need not carry a /tactile (it comes every other tick); waiting for
        one stamped t would wait for ever. ``observation`` then takes the frames up to t, or the
        earliest one after it."""
        store = self.inputs[topic]
        return ns in store or (not self.started and bool(store))

    def _inputs_for(self, ns: int):
        if self.lockstep:
            return self._stamped("odom", ns), self._stamped("waypoint", ns)
        newest = [self.inputs[t][max(self.inputs[t])] if self.inputs[t] else None for t in ("odom", "waypoint")]
        return tuple(newest)

    def _missing_inputs(self, ns: int, odom, waypoint) -> list[str]:
        """The inputs a policy step at ``ns`` lacks: lockstep, those not stamped t; free running,
        those absent or older than input_timeout."""
        if self.lockstep:
            missing = [n for n, m in (("/odom", odom), ("/waypoint", waypoint)) if m is None]
            if self.reads_state:
                missing += ["/imu/data"] if not self._has("imu", ns) else []
                missing += ["/tactile"] if self.touch and not self._has("tactile", ns) else []
            return missing
        oldest = ns - int(self.input_timeout * 1e9)
        topics = [("/odom", "odom"), ("/waypoint", "waypoint")]
        if self.reads_state:
            topics += [("/imu/data", "imu")] + ([("/tactile", "tactile")] if self.touch else [])
        newest = {name: max(self.inputs[key], default=None) for name, key in topics}
        return [name for name, t in newest.items() if t is None or t < oldest]

    def observation(self, ns: int, odom, waypoint) -> NavObservation:
        """What a policy decides on: the pose, the waypoint, and (for the learned policies) the
        joint positions and the IMU orientation stamped t (free running: the newest before) and
        the last TACTILE_FRAMES taxel frames stamped up to t, oldest first."""
        states, imu_store, tactile = self.inputs["states"].get(ns), self.inputs["imu"], self.inputs["tactile"]
        joints = np.asarray(states, float) if states is not None else np.zeros(N)
        upto = [k for k in imu_store if k <= ns]
        imu = imu_store[ns] if ns in imu_store else imu_store[max(upto)] if upto else np.array([1.0, 0.0, 0.0, 0.0])
        frames = sorted(k for k in tactile if k <= ns)[-TACTILE_FRAMES:] or sorted(tactile)[:1]
        cloud = [np.asarray(tactile[k], np.float32) for k in frames]     # (207,) forces or (207, 4) points
        taxels = np.array([c if c.ndim == 1 else c[:, 3] for c in cloud], np.float32).reshape(-1, N_TAXELS)
        if cloud and all(c.ndim == 2 for c in cloud):                   # x, y, z, force of each taxel
            return NavObservation(*odom, *waypoint, joints, imu, taxels, np.stack(cloud)[..., :3])
        return NavObservation(*odom, *waypoint, joints, imu, taxels)
