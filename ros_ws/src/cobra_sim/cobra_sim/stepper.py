"""/cobra_sim's schedule without ROS: when the sim steps and what each tick publishes, what
sim_node.py wraps and what the in-process cave evaluation (cobra_bringup.evaluation.caves)
drives, so both run the same code.

``tick()`` is the tick now due, with the flags of what goes out at it (/joint_states, /clock
and /imu/data every tick; /odom at ``odom_rate``, /tactile at the sim's tactile rate).
``put(ns, effort)`` hands it a validated command (efforts in joint order, N·m), ``update()``
steps when it should and returns the next tick, or None while it waits:
- lockstep: the sim steps on the command stamped with the tick now due, and on nothing else
  (an answer to an earlier tick, or a stray publisher's, is ignored);
- realtime: every call steps, with the newest command held (zero-order hold) while it is at
  most STALE_NS old in sim time; past that the joints hold the posture they had when it went
  stale, through a PID of cobra_joint_ctrl (``Tick.hold``: "stale" on the step that began the
  hold, "fresh" on the one that ended it).
A step that diverges (cobra_sim.core.SimulationDiverged: the robot is put back in its last safe
state) says so in ``Tick.diverged``; sim time goes on.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cobra_joint_ctrl.pid import JointPID
from cobra_sim.core import CobraSim, SimulationDiverged

STALE_NS = 50_000_000     # a command older than 50 ms of sim time is stale (realtime)
MODES = ("lockstep", "realtime")


@dataclass
class Tick:
    ns: int
    odom: bool                      # /odom goes out at this tick
    tactile: bool                   # /tactile goes out at this tick
    diverged: str | None = None     # the step to this tick diverged (the message)
    hold: str | None = None         # realtime: "stale" or "fresh" (module docstring)


class SimStepper:
    def __init__(self, sim: CobraSim, mode: str = "lockstep", odom_rate: float = 20.0, hold: JointPID | None = None):
        if mode not in MODES:
            raise ValueError(f"mode: expected one of {MODES}, got {mode!r}")
        if mode == "realtime" and hold is None:
            raise ValueError("realtime: a hold PID is needed for stale commands")
        self.sim, self.mode, self.hold = sim, mode, hold
        self.odom_every, self.tactile_every = sim.ticks_per(odom_rate), sim.tactile_every
        self.tick_ns = int(round(sim.control_dt * 1e9))
        self.ticks = 0
        self.command: tuple[int, np.ndarray] | None = None     # (stamp, effort)
        self.stale = False

    @property
    def now_ns(self) -> int:
        return self.ticks * self.tick_ns

    def tick(self) -> Tick:
        k = self.ticks
        return Tick(self.now_ns, k % self.odom_every == 0, k % self.tactile_every == 0)

    def put(self, ns: int, effort: np.ndarray) -> bool:
        """A command stamped ``ns``; whether it is taken (lockstep: the tick now due; realtime:
        not older than the one held)."""
        if self.mode == "lockstep":
            if ns != self.now_ns:
                return False
        elif self.command is not None and ns < self.command[0]:
            return False
        self.command = (ns, np.asarray(effort, float))
        return True

    def update(self) -> Tick | None:
        """Step if it should (module docstring): the next tick, or None (lockstep: no command yet)."""
        hold = None
        if self.mode == "lockstep":
            if self.command is None or self.command[0] != self.now_ns:
                return None
            effort = self.command[1]
        elif self.command is not None and self.now_ns - self.command[0] <= STALE_NS:
            effort = self.command[1]
            if self.stale:
                self.stale, hold = False, "fresh"
        else:
            sim = self.sim
            if not self.stale:
                self.stale, hold = True, "stale"
                self.hold.reset(sim.joint_positions())
            effort = self.hold.update(self.hold.target, sim.joint_positions(), sim.joint_velocities(), sim.control_dt)
        diverged = None
        try:
            self.sim.step(effort)
        except SimulationDiverged as exc:
            diverged = str(exc)
            if self.hold is not None:
                self.hold.reset(self.sim.joint_positions())
        self.ticks += 1
        t = self.tick()
        t.diverged, t.hold = diverged, hold
        return t
