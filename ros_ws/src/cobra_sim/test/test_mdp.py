import math

import numpy as np
import pytest

from cobra_sim import mdp


def test_state_layout():
    q = np.arange(11) * 0.1
    s = mdp.robot_state(q, np.array([1.0, 0, 0, 0]), np.array([1.0, 2, 0]), mdp.yaw_quat(math.pi / 2),
                        np.array([1.0, 5, 0]), mdp.yaw_quat(math.pi))
    assert s.shape == (mdp.STATE_DIM,)
    assert s[:11] == pytest.approx(q)
    assert s[11:14] == pytest.approx([0, 0, -1])                 # gravity in an upright head
    assert s[14:17] == pytest.approx([3, 0, 0])                  # goal 3 m straight ahead
    assert s[17:21] == pytest.approx([0, 0, 1, math.pi / 2])     # goal turned 90 deg left


def test_state_at_the_robot_frame_is_the_state_in_float32():
    rng = np.random.default_rng(0)
    q, imu = rng.normal(size=11), rng.normal(size=4)
    imu /= np.linalg.norm(imu)
    goal, goal_quat = np.array([1.0, 5, 0.3]), mdp.yaw_quat(2.0)
    s = mdp.robot_state_at(q, imu, 1.0, 2.0, 0.1, 0.7, goal, goal_quat)
    assert s.dtype == np.float32
    assert s == pytest.approx(mdp.robot_state(q, imu, np.array([1.0, 2, 0.1]), mdp.yaw_quat(0.7), goal, goal_quat),
                              rel=1e-6, abs=1e-6)


def test_reward_terms():
    r1, r2 = mdp.reward(2.0, 1.5)
    assert r1 == pytest.approx(1 / 1.6) and r2 == pytest.approx(0.5)


def test_quaternion_helpers():
    q = mdp.yaw_quat(0.8)
    assert mdp.quat_yaw(q) == pytest.approx(0.8)
    assert mdp.quat_rotate(q, np.array([1.0, 0, 0])) == pytest.approx([math.cos(0.8), math.sin(0.8), 0])
    assert mdp.quat_mul(q, mdp.quat_conj(q)) == pytest.approx([1, 0, 0, 0])
    assert mdp.axis_angle(np.array([1.0, 0, 0, 0])) == pytest.approx([0, 0, 1, 0])
    assert mdp.axis_angle(-mdp.yaw_quat(0.5)) == pytest.approx([0, 0, 1, 0.5])
