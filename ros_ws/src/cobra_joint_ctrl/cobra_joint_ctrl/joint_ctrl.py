"""/joint_ctrl's logic without ROS: the PID loop (cobra_joint_ctrl.pid) and its schedule, what
joint_ctrl_node.py wraps and what the in-process cave evaluation (cobra_bringup.evaluation.caves)
drives, so both run the same code.

``put`` hands it the validated inputs by stamp (``states``: (positions, velocities) of a
/joint_states tick; ``targets``: (positions, velocities or None) of /joint_targets), and
``update()`` answers every tick it can, oldest first, with the effort stamped t:
- lockstep: tick t pairs with the targets of ``delay`` ticks before (1, the default: those of
  the tick before, so that /local_nav computes the next targets beside the sim, a one-tick
  pipeline delay the same in every run; 0: its own). The first tick, with none before it,
  pairs with its own. A tick whose targets have not come waits for them (``Wait``);
- realtime: each tick takes the newest targets; targets older than ``command_timeout`` (sim
  s) are stale, and the joints hold the posture measured when they went stale until fresh
  targets come (``Answer.hold``: "stale" on the tick the hold began, "fresh" on the one it ended).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cobra_joint_ctrl.pid import JointPID

DEPTH = 64          # stamps kept per input


@dataclass
class Answer:
    ns: int
    effort: np.ndarray
    hold: str | None = None       # realtime: "stale" (the hold began) or "fresh" (it ended) at this tick


@dataclass
class Wait:
    """Lockstep: the next tick waits for the targets stamped ``key``."""
    tick: int
    key: int

    @property
    def what(self) -> str:
        return f"/joint_targets stamped t={self.key / 1e9:.2f} s"


class JointCtrl:
    def __init__(self, pid: JointPID, lockstep: bool = True, delay: int = 1, command_timeout: float = 0.2):
        if delay not in (0, 1):
            raise ValueError(f"target_delay_ticks: 0 or 1, got {delay!r}")
        self.pid, self.lockstep, self.delay = pid, bool(lockstep), int(delay)
        self.command_timeout = float(command_timeout)
        self.inputs: dict[str, dict[int, tuple]] = {"states": {}, "targets": {}}
        self.last_tick = -1               # the last tick answered
        self.newest: tuple[int, tuple] | None = None    # realtime: the newest targets (stamp, value)
        self.hold_posture: np.ndarray | None = None

    def put(self, topic: str, ns: int, value: tuple) -> None:
        """An input stamped ``ns``; the first value of a stamp is kept, the last DEPTH stamps are."""
        store = self.inputs[topic]
        if topic == "targets" and (self.newest is None or ns >= self.newest[0]):
            self.newest = (ns, value)
        if ns in store:
            return
        store[ns] = value
        while len(store) > DEPTH:
            del store[min(store)]

    def comes_again(self, ns: int) -> bool:
        """Lockstep: the tick answered last came again (its answer was lost: the node sends it again)."""
        return self.lockstep and ns == self.last_tick

    def update(self) -> tuple[list[Answer], Wait | None]:
        """Answer the waiting ticks, oldest first: (the answers, what the next one waits for or None)."""
        answers: list[Answer] = []
        for ns in sorted(k for k in self.inputs["states"] if k > self.last_tick):
            out = self._answer(ns)
            if isinstance(out, Wait):
                return answers, out
            answers.append(out)
        return answers, None

    def _answer(self, ns: int) -> Answer | Wait:
        q, qd = self.inputs["states"][ns]
        hold = None
        if self.lockstep:
            key = ns if (self.delay == 0 or self.last_tick < 0) else self.last_tick
            paired = self.inputs["targets"].get(key)
            if paired is None:
                return Wait(ns, key)
            target, target_velocity = paired
        else:
            (target, target_velocity), hold = self._current_targets(ns, q)
        dt = (ns - self.last_tick) / 1e9 if self.last_tick >= 0 else 0.0
        if dt <= 0.0:
            dt = 0.01
        effort = self.pid.update(target, q, qd, dt, target_velocity)
        self.last_tick = ns
        for store in self.inputs.values():     # the next tick pairs with targets(ns) at the oldest
            for old in [k for k in store if k < ns]:
                del store[old]
        return Answer(ns, effort, hold)

    def _current_targets(self, ns: int, q: np.ndarray):
        if self.newest is not None and ns - self.newest[0] <= self.command_timeout * 1e9:
            fresh = "fresh" if self.hold_posture is not None else None
            self.hold_posture = None
            return self.newest[1], fresh
        if self.hold_posture is None:
            self.hold_posture = np.array(q, float)
            return (self.hold_posture, None), "stale"
        return (self.hold_posture, None), None
