"""The paper's MDP pieces (section 3.2), as pure functions shared by the env and the nodes.

State (21-D, in this order):
    [0:11]  joint positions q (rad), joint_1..joint_11
    [11:14] IMU: gravity direction in the head (IMU) frame, a unit vector. It is what the
            accelerometer reads at rest and is ego-centric; the paper says only "IMU (3)".
    [14:17] translation from the robot frame to the goal frame, in the robot frame (m)
    [17:21] relative rotation robot -> goal as axis-angle: unit axis (3) and angle (rad, 1)
Reward:  r1 = 1 / (0.1 + d_t),  r2 = d_{t-1} - d_t,  d = horizontal robot-goal distance (m).
Quaternions are (w, x, y, z), as in MuJoCo; vectors and quaternions are float64 arrays.
"""

from __future__ import annotations

import math

import numba
import numpy as np

STATE_DIM = 21
GOAL_DISTANCE = (2.0, 4.0)   # m: the default range of an episode's goal distance (the env's, the
                             # horizon of a policy trained on it)


# The helpers are compiled (numba): they sit on the env's per-tick path, where numpy's
# per-call cost on 3- and 4-vectors was most of the work (np.cross alone cost ~40 us).
# They take float64 arrays.

@numba.njit(cache=True, nogil=True)
def quat_conj(q):
    return np.array([q[0], -q[1], -q[2], -q[3]])


@numba.njit(cache=True, nogil=True)
def quat_mul(a, b):
    w1, x1, y1, z1 = a[0], a[1], a[2], a[3]
    w2, x2, y2, z2 = b[0], b[1], b[2], b[3]
    return np.array([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
                     w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
                     w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2])


@numba.njit(cache=True, nogil=True)
def quat_rotate(q, v):
    """Rotate vector v by unit quaternion q: v + 2 u x (u x v + w v), u = q[1:]."""
    w, x, y, z = q[0], q[1], q[2], q[3]
    tx = y * v[2] - z * v[1] + w * v[0]
    ty = z * v[0] - x * v[2] + w * v[1]
    tz = x * v[1] - y * v[0] + w * v[2]
    return np.array([v[0] + 2.0 * (y * tz - z * ty), v[1] + 2.0 * (z * tx - x * tz),
                     v[2] + 2.0 * (x * ty - y * tx)])


@numba.njit(cache=True, nogil=True)
def yaw_quat(yaw):
    return np.array([math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])


@numba.njit(cache=True, nogil=True)
def quat_yaw(q):
    w, x, y, z = q[0], q[1], q[2], q[3]
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


@numba.njit(cache=True, nogil=True)
def axis_angle(q):
    """(axis x, y, z, angle) of unit quaternion q, angle in [0, pi]; axis z-up when angle is 0."""
    sign = 1.0 if q[0] >= 0 else -1.0
    w, x, y, z = sign * q[0], sign * q[1], sign * q[2], sign * q[3]
    s = math.sqrt(x * x + y * y + z * z)
    if s < 1e-9:
        return np.array([0.0, 0.0, 1.0, 0.0])
    return np.array([x / s, y / s, z / s, 2.0 * math.atan2(s, w)])


@numba.njit(cache=True, nogil=True)
def gravity_in_frame(q_frame):
    """Unit gravity direction (0, 0, -1) expressed in the frame of orientation q_frame."""
    return quat_rotate(quat_conj(q_frame), np.array([0.0, 0.0, -1.0]))


@numba.njit(cache=True, nogil=True)
def robot_state(joint_pos, imu_quat, robot_pos, robot_quat, goal_pos, goal_quat):
    """The 21-D state of the paper from raw quantities (see the module docstring)."""
    n = joint_pos.shape[0]
    out = np.empty(n + 10)
    out[:n] = joint_pos
    out[n:n + 3] = gravity_in_frame(imu_quat)
    inv = quat_conj(robot_quat)
    out[n + 3:n + 6] = quat_rotate(inv, goal_pos - robot_pos)
    out[n + 6:n + 10] = axis_angle(quat_mul(inv, goal_quat))
    return out


@numba.njit(cache=True, nogil=True)
def robot_state_at(joint_pos, imu_quat, x, y, z, yaw, goal_pos, goal_quat):
    """robot_state for the robot frame (x, y, z, yaw) of CobraSim.robot_frame, as float32 (the
    observation's dtype), in one compiled call: the env's per-tick path."""
    return robot_state(joint_pos, imu_quat, np.array([x, y, z]), yaw_quat(yaw), goal_pos,
                       goal_quat).astype(np.float32)


def goal_distance(robot_pos, goal_pos) -> float:
    return math.hypot(goal_pos[0] - robot_pos[0], goal_pos[1] - robot_pos[1])


def reward(d_prev: float, d_now: float) -> tuple[float, float]:
    """(r1, r2) of the paper."""
    return 1.0 / (0.1 + d_now), d_prev - d_now
