"""/local_nav's logic without ROS: what local_nav_node.py wraps, and what the in-process cave
evaluation (cobra_bringup.evaluation.caves) drives, so both run the same code.

Every policy step (``policy_period``, 0.5 s of sim time, or the policy's own ``period``: rj's
0.1 s) the policy (cobra_local_nav.policies) decides the CPG inputs of one or more gaits from
a NavObservation; every control tick the CPG bank (one CPG per gait: six for the Adaptors,
one otherwise) is integrated, and joint j follows channel j of the gait chosen for it (paper
Fig. 5b), clipped to the joint range; the bank's phases are independent or shared as the
policy was trained (its ``phase``; cpg.CPGBank). A policy that answers joint targets (rj)
has them held until its next step instead.
"""

from __future__ import annotations

import numpy as np

from cobra_common.contract import N_JOINTS
from cobra_local_nav.cpg import CPGBank
from cobra_local_nav.gaits import cpg_config
from cobra_local_nav.observation import NavObservation
from cobra_local_nav.policies import Decision, ScriptedSteering, make_policy

N = N_JOINTS


class LocalNav:
    def __init__(self, policy: str = "scripted_sidewinding", joint_range: float = 1.5708, dt: float = 0.01,
                 policy_period: float = 0.5):
        self.policy_name, self.policy = policy, make_policy(policy)     # PolicyError: why not
        self.pending = None
        self.limit, self.dt, self.policy_period = float(joint_range), float(dt), float(policy_period)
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
        return not isinstance(self.next_policy, ScriptedSteering)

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
