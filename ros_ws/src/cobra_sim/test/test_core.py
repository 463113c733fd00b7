import math

import numpy as np
import pytest

from cobra_sim import mdp
from cobra_sim.core import CobraSim, SimulationDiverged


def test_robot_frame_and_imu_at_rest(flat_world):
    sim = CobraSim(flat_world)
    sim.reset(0.5, -0.2, 0.7)
    for _ in range(100):
        sim.step(np.zeros(11))
    pos, yaw = sim.robot_pose()
    assert yaw == pytest.approx(0.7, abs=0.02)                   # heading of the body axis
    assert pos[:2] == pytest.approx([0.5, -0.2], abs=0.03)       # origin: the CoM
    masses = sim.model.body_mass[sim.info.link_body_ids]
    assert pos == pytest.approx(masses @ sim.link_positions() / masses.sum())
    imu = sim.imu()
    assert np.linalg.norm(imu["accel"]) == pytest.approx(9.81, rel=0.02)
    assert np.linalg.norm(imu["gyro"]) < 0.2    # a straight chain is a cylinder: it may roll slowly
    up_in_head = mdp.quat_rotate(mdp.quat_conj(imu["orientation"]), np.array([0.0, 0, 1]))
    assert imu["accel"] / 9.81 == pytest.approx(up_in_head, abs=0.03)  # accelerometer reads -g
    lin, rate = sim.robot_velocity()
    assert np.linalg.norm(lin) < 0.02


def test_heading_points_to_head(flat_world):
    sim = CobraSim(flat_world)
    for yaw in (-3.0, -1.0, 0.0, 2.0, 3.1):
        sim.reset(0, 0, yaw)
        assert math.cos(sim.heading() - yaw) > 0.9999


def test_divergence_is_detected_and_reset(flat_world, caplog):
    sim = CobraSim(flat_world)
    sim.reset(1.0, 1.0, 0.0)
    sim.data.qvel[sim.info.joint_dof_adr[3]] = 1e12
    with pytest.raises(SimulationDiverged, match="diverged"):
        sim.step(np.zeros(11))
    assert sim.divergences == 1 and "diverged" in caplog.text
    assert np.all(np.isfinite(sim.data.qpos)) and np.abs(sim.data.qvel).max() == 0
    assert sim.com()[:2] == pytest.approx([1.0, 1.0], abs=0.01)
    t = sim.data.time
    sim.step(np.zeros(11))                                        # it runs on after the reset
    assert sim.divergences == 1 and sim.data.time > t and np.all(np.isfinite(sim.data.qpos))


def test_divergence_goes_back_to_the_last_safe_second_and_time_runs_on(flat_world):
    sim = CobraSim(flat_world)
    sim.reset(1.0, 1.0, 0.0)
    wave = lambda k: 3.0 * np.sin(0.05 * k + np.arange(11))      # noqa: E731  a crawl that moves the CoM
    for k in range(250):                                          # 2.5 s: the safe state is that of t = 2 s
        sim.step(wave(k))
        if k == 199:
            safe_qpos = sim.data.qpos.copy()     # (xipos lag one physics step behind qpos)
    t_before = sim.time
    sim.data.qvel[sim.info.joint_dof_adr[3]] = 1e12
    with pytest.raises(SimulationDiverged, match="state of t=2.00 s"):
        sim.step(np.zeros(11))
    assert sim.divergences == 1
    assert sim.time >= t_before                                   # the clock never runs back
    assert sim.data.qpos == pytest.approx(safe_qpos, abs=1e-12) and np.abs(sim.data.qvel).max() == 0
    for k in range(10):
        sim.step(wave(k))                                         # and it runs on
    assert np.all(np.isfinite(sim.data.qpos))


def test_nan_state_is_detected(flat_world):
    sim = CobraSim(flat_world)
    sim.data.qpos[0] = np.nan
    with pytest.raises(SimulationDiverged):
        sim.step(np.zeros(11))


def test_effort_checks(flat_world):
    sim = CobraSim(flat_world)
    with pytest.raises(ValueError, match="11 values"):
        sim.step(np.zeros(10))
    sim.step(np.full(11, np.nan))                                  # non-finite: no torque
    assert np.all(sim.data.ctrl == 0)


def test_torque_speed_envelope(flat_world):
    sim = CobraSim(flat_world)
    dof = sim.info.joint_dof_adr
    sim.data.qvel[dof] = 2.4                                      # half the no-load speed
    driving = sim.clamp_effort(np.full(11, 10.0))
    braking = sim.clamp_effort(np.full(11, -10.0))
    assert driving == pytest.approx(np.full(11, 5.0))
    assert braking == pytest.approx(np.full(11, -10.0))
    sim.data.qvel[dof] = 10.0
    assert np.all(sim.clamp_effort(np.full(11, 3.0)) == 0)
