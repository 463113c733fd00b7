import numpy as np
import pytest

from cobra_joint_ctrl.pid import JointPID, load_gains
from cobra_sim.core import CobraSim
from cobra_sim.tick_kernel import pid_to_ctrl


def test_the_compiled_tick_sets_what_the_pid_and_the_servo_clamp_would(flat_world):
    """pid_to_ctrl against JointPID.update on the range-clamped targets, then the servo clamp,
    tick by tick: the same efforts, the same PID state, with targets beyond the joint range and
    a NaN (no data: the joint holds its last target)."""
    sim = CobraSim(flat_world)
    ref = CobraSim(flat_world)
    pid, ref_pid = JointPID(11, load_gains(11)), JointPID(11, load_gains(11))
    limit = sim.params.robot["joint_range"]
    scratch = np.zeros((2, 11))
    rng = np.random.default_rng(1)
    for k in range(60):
        targets = rng.uniform(-2.0, 2.0, 11) * limit
        if k % 7 == 3:
            targets[k % 11] = np.nan
        pid_to_ctrl(pid, sim, targets, limit, scratch)
        effort = ref_pid.update(np.clip(targets, -limit, limit), ref.joint_positions(), ref.joint_velocities(),
                                ref.control_dt)
        assert sim.data.ctrl[:11] == pytest.approx(ref.clamp_effort(effort), abs=0, rel=0)
        assert pid.command == pytest.approx(effort, abs=0, rel=0)
        assert pid.integral == pytest.approx(ref_pid.integral, abs=0, rel=0)
        assert np.array_equal(pid.target, ref_pid.target)
        sim.step_ctrl()
        ref.step(effort)
    assert np.array_equal(sim.data.qpos, ref.data.qpos)
    assert np.abs(sim.data.ctrl[:11]).max() > 0        # it drove the joints
