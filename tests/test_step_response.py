"""The PID of config/pid.yaml closes the loop on the model without oscillation."""

import numpy as np

from cobra_joint_ctrl.pid import JointPID, load_gains
from cobra_sim.core import CobraSim


def test_step_response_settles_without_oscillation(flat_world):
    sim = CobraSim(flat_world)
    pid = JointPID(11, load_gains(11))
    step = np.zeros(11)
    # joint_2 (pitch) lifts the head module, joint_3 (yaw) swings two links over the ground;
    # a joint mid-body could not: half the body weighs more than a 10 N·m servo can lift.
    step[[1, 2]] = 0.4
    trace = []
    for _ in range(150):                  # 1.5 s
        sim.step(pid.update(step, sim.joint_positions(), sim.joint_velocities(), sim.control_dt))
        trace.append(sim.joint_positions()[[1, 2]])
    trace = np.array(trace)
    final = trace[-50:].mean(axis=0)
    assert np.all(np.abs(final - 0.4) < 0.02)                    # within 5 % of the step
    assert np.all(trace.max(axis=0) - 0.4 < 0.1 * 0.4)          # overshoot under 10 %
    assert np.all(trace[30] > 0.8 * 0.4)                         # 80 % of the way after 0.3 s
    # No sustained oscillation: after 1 s the joints stay inside a +/- 7.5 % band. (What is
    # left is stick-slip of the shell on the ground, about 0.01 rad.)
    assert np.all(np.abs(trace[100:] - 0.4) < 0.075 * 0.4)
