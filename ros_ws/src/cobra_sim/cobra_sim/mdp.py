"""The paper's MDP pieces (section 3.2), as pure functions shared by the env and the nodes.

State (21-D, in this order):
    [0:11]  joint positions q (rad), joint_1..joint_11
    [11:14] IMU: gravity direction in the head (IMU) frame, a unit vector. It is what the
            accelerometer reads at rest and is ego-centric; the paper says only "IMU (3)".
    [14:17] translation from the robot frame to the goal frame, in the robot frame (m)
    [17:21] relative rotation robot -> goal as axis-angle: unit axis (3) and angle (rad, 1)
Reward:  r1 = 1 / (0.1 + d_t),  r2 = d_{t-1} - d_t,  d = horizontal robot-goal distance (m).
Quaternions are (w, x, y, z), as in MuJoCo.
"""

from __future__ import annotations

import math

import numpy as np

STATE_DIM = 21


# The quaternion helpers work on 4-sequences with scalar math: for single quaternions that is
# several times faster than numpy (np.cross alone costs ~40 us here), and they sit on the
# per-tick path of the env.

def quat_conj(q) -> np.ndarray:
    return np.array([q[0], -q[1], -q[2], -q[3]])


def quat_mul(a, b) -> np.ndarray:
    w1, x1, y1, z1 = (float(v) for v in a)
    w2, x2, y2, z2 = (float(v) for v in b)
    return np.array([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
                     w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
                     w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2])


def quat_rotate(q, v) -> np.ndarray:
    """Rotate vector v by unit quaternion q: v + 2 u x (u x v + w v), u = q[1:]."""
    w, x, y, z = (float(c) for c in q)
    vx, vy, vz = (float(c) for c in v)
    tx, ty, tz = (y * vz - z * vy + w * vx, z * vx - x * vz + w * vy, x * vy - y * vx + w * vz)
    return np.array([vx + 2.0 * (y * tz - z * ty), vy + 2.0 * (z * tx - x * tz),
                     vz + 2.0 * (x * ty - y * tx)])


def yaw_quat(yaw: float) -> np.ndarray:
    return np.array([math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])


def quat_yaw(q) -> float:
    w, x, y, z = (float(c) for c in q)
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


def axis_angle(q) -> np.ndarray:
    """(axis x, y, z, angle) of unit quaternion q, angle in [0, pi]; axis z-up when angle is 0."""
    w, x, y, z = (float(c) for c in q)
    if w < 0:
        w, x, y, z = -w, -x, -y, -z
    s = math.sqrt(x * x + y * y + z * z)
    if s < 1e-9:
        return np.array([0.0, 0.0, 1.0, 0.0])
    return np.array([x / s, y / s, z / s, 2.0 * math.atan2(s, w)])


def gravity_in_frame(q_frame) -> np.ndarray:
    """Unit gravity direction (0, 0, -1) expressed in the frame of orientation q_frame."""
    return quat_rotate(quat_conj(q_frame), (0.0, 0.0, -1.0))


def robot_state(joint_pos, imu_quat, robot_pos, robot_quat, goal_pos, goal_quat) -> np.ndarray:
    """The 21-D state of the paper from raw quantities (see the module docstring)."""
    inv = quat_conj(robot_quat)
    offset = quat_rotate(inv, [float(g) - float(r) for g, r in zip(goal_pos, robot_pos)])
    rel = quat_mul(inv, goal_quat)
    return np.concatenate([joint_pos, gravity_in_frame(imu_quat), offset, axis_angle(rel)])


def goal_distance(robot_pos, goal_pos) -> float:
    return math.hypot(float(goal_pos[0]) - float(robot_pos[0]), float(goal_pos[1]) - float(robot_pos[1]))


def reward(d_prev: float, d_now: float) -> tuple[float, float]:
    """(r1, r2) of the paper."""
    return 1.0 / (0.1 + d_now), d_prev - d_now
