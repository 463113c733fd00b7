"""The env's control tick up to the physics, in one compiled call (cobra_sim.env).

One env step is: the joint targets clamped to the joint range, the PID of cobra_joint_ctrl,
the servo's torque-speed clamp of cobra_sim.core, and the physics. Called one by one from
Python those pieces cost more than the arithmetic inside them (argument checks, copies, a
kernel dispatch each: ~3.7 us a tick against ~80 us of physics, timed ad hoc), so ``pid_to_ctrl`` chains the
same compiled kernels, ``cobra_joint_ctrl.pid.pid_step`` and ``cobra_sim.kernels.clamp_to_servo``,
and writes the efforts straight into MjData.ctrl; ``CobraSim.step_ctrl`` then steps. The
formulas live in those two kernels only. ``scripts/bench.py sim`` measures the env's overhead.
"""

from __future__ import annotations

import numba

from cobra_joint_ctrl.pid import JointPID, pid_step
from cobra_sim.core import CobraSim
from cobra_sim.kernels import clamp_to_servo


@numba.njit(cache=True, nogil=True)
def _pid_to_ctrl(targets, limit, position, velocity, qd_ref, dt, kp, ki, kd, i_clamp, u_max, kb,
                 held, integral, command, clamped, qvel, dof_adr, tau_stall, qd_no_load, ctrl):
    for j in range(targets.shape[0]):       # the joint range; NaN (no data) passes to the PID
        t = targets[j]
        clamped[j] = limit if t > limit else (-limit if t < -limit else t)
    pid_step(clamped, position, velocity, qd_ref, dt, kp, ki, kd, i_clamp, u_max, kb, held, integral, command)
    clamp_to_servo(command, qvel, dof_adr, tau_stall, qd_no_load, ctrl)


def pid_to_ctrl(pid: JointPID, sim: CobraSim, targets, limit: float, scratch) -> None:
    """``sim``'s ctrl = servo clamp of ``pid``'s effort for ``targets`` (float64, one per joint)
    clamped to +-``limit`` rad, over one control tick, as ``pid.update`` with no target
    velocity then ``sim.step`` would set it; ``pid.command`` holds the effort. ``scratch`` is
    (2, n) float64 of the caller's: row 0 zeros (the target velocity), row 1 the clamped targets."""
    g = pid.gains
    _pid_to_ctrl(targets, limit, sim.q_view, sim.qd_view, scratch[0], sim.control_dt, g.kp, g.ki, g.kd,
                 g.i_clamp, g.effort_limit, g.kb, pid.target, pid.integral, pid.command, scratch[1],
                 sim.data.qvel, sim._dadr, sim.torque_limit, sim.no_load_speed, sim._ctrl)
