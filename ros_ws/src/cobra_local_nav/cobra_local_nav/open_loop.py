"""Gait presets run open loop (unsteered) on the simulation core: CPG -> PID -> CobraSim, at the control tick.

Used by the demo, the benchmark and the tests that check each gait moves the robot. (The
/local_nav node adds steering toward a waypoint on top of the same pieces.)
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from cobra_joint_ctrl.pid import JointPID, load_gains
from cobra_local_nav.cpg import CPG
from cobra_local_nav.gaits import cpg_config, get_gait
from cobra_sim.core import CobraSim


@dataclass
class GaitLog:
    """What a run recorded, one row per sample (``sample_every`` control ticks)."""

    time: list = field(default_factory=list)
    com: list = field(default_factory=list)
    tactile: list = field(default_factory=list)

    def arrays(self) -> dict:
        return {k: np.asarray(v) for k, v in self.__dict__.items()}


class GaitRunner:
    def __init__(self, sim: CobraSim, gait: str):
        self.sim = sim
        self.gait = get_gait(gait)
        n = sim.n_joints
        self.pid = JointPID(n, load_gains(n))
        cfg = cpg_config()
        self.cpg = CPG(n, a=cfg["a"], mu=cfg["mu"], dt=sim.control_dt)
        self.cpg.set_inputs(*self.gait.cpg_inputs(n, sim.params.joint_is_yaw()[0]))
        self.cpg.reset()
        self.limit = sim.params.robot["joint_range"]
        self.pid.reset(sim.joint_positions())

    def tick(self) -> None:
        sim = self.sim
        target = np.clip(self.cpg.step(), -self.limit, self.limit)
        sim.step(self.pid.update(target, sim.joint_positions(), sim.joint_velocities(), sim.control_dt))

    def run(self, seconds: float, sample_every: int = 2, tactile: bool = True) -> GaitLog:
        """Run for ``seconds``; sample CoM (and taxels) every ``sample_every`` ticks (50 Hz)."""
        log = GaitLog()
        for k in range(int(round(seconds / self.sim.control_dt))):
            self.tick()
            if (k + 1) % sample_every == 0:
                log.time.append(self.sim.time)
                log.com.append(self.sim.com())
                if tactile:
                    log.tactile.append(self.sim.tactile())
        return log


def speed(log: GaitLog, skip: float = 2.0) -> float:
    """Mean horizontal CoM speed (m/s) after the first ``skip`` seconds."""
    t, com = np.asarray(log.time), np.asarray(log.com)
    keep = t >= t[0] + skip
    d = np.linalg.norm(com[keep][-1, :2] - com[keep][0, :2])
    return float(d / (t[keep][-1] - t[keep][0]))
