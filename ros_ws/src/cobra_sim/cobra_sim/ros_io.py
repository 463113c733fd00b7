"""Conversions between the simulation core and the ROS messages of the interface contract.

Only message construction and parsing lives here (sensor_msgs_py is not installable, so
PointCloud2 is packed and unpacked with numpy). Frames: ``odom`` is the world, ``base_link``
the robot frame of cobra_sim.core, ``imu_link`` the head IMU site, ``map`` the cave grid
(coincident with odom: ground truth stands in for localization).
"""

from __future__ import annotations

import numpy as np
from builtin_interfaces.msg import Time
from geometry_msgs.msg import Pose
from nav_msgs.msg import OccupancyGrid, Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Imu, JointState, PointCloud2, PointField

from cobra_common.contract import JOINT_NAMES
from cobra_common.tick_sync import split_ns


# /tactile point layout: float32 x, y, z (odom frame, m), float32 force (N), uint16 link.
CLOUD_DTYPE = np.dtype([("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("force", "<f4"), ("link", "<u2")])
CLOUD_FIELDS = [PointField(name="x", offset=0, datatype=PointField.FLOAT32, count=1),
                PointField(name="y", offset=4, datatype=PointField.FLOAT32, count=1),
                PointField(name="z", offset=8, datatype=PointField.FLOAT32, count=1),
                PointField(name="force", offset=12, datatype=PointField.FLOAT32, count=1),
                PointField(name="link", offset=16, datatype=PointField.UINT16, count=1)]


def ros_time(ns: int) -> Time:
    sec, nanosec = split_ns(ns)
    return Time(sec=sec, nanosec=nanosec)


def clock_msg(ns: int) -> Clock:
    return Clock(clock=ros_time(ns))


def joint_state_msg(ns: int, position, velocity, effort, names=JOINT_NAMES) -> JointState:
    msg = JointState()
    msg.header.stamp = ros_time(ns)
    msg.name = list(names)
    msg.position = [float(v) for v in position]
    msg.velocity = [float(v) for v in velocity]
    msg.effort = [float(v) for v in effort]
    return msg


def imu_msg(ns: int, imu: dict) -> Imu:
    """Head IMU: orientation (w, x, y, z in the core) -> geometry_msgs (x, y, z, w)."""
    msg = Imu()
    msg.header.stamp = ros_time(ns)
    msg.header.frame_id = "imu_link"
    w, x, y, z = (float(v) for v in imu["orientation"])
    msg.orientation.x, msg.orientation.y, msg.orientation.z, msg.orientation.w = x, y, z, w
    gx, gy, gz = (float(v) for v in imu["gyro"])
    msg.angular_velocity.x, msg.angular_velocity.y, msg.angular_velocity.z = gx, gy, gz
    ax, ay, az = (float(v) for v in imu["accel"])
    msg.linear_acceleration.x, msg.linear_acceleration.y, msg.linear_acceleration.z = ax, ay, az
    # Ground truth: covariances are zero (known), not -1 (unavailable).
    return msg


def odom_msg(ns: int, position, yaw: float, linear_velocity, yaw_rate: float) -> Odometry:
    msg = Odometry()
    msg.header.stamp = ros_time(ns)
    msg.header.frame_id = "odom"
    msg.child_frame_id = "base_link"
    p = msg.pose.pose
    p.position.x, p.position.y, p.position.z = (float(v) for v in position)
    p.orientation.z, p.orientation.w = float(np.sin(yaw / 2)), float(np.cos(yaw / 2))
    # Twist in the child frame (REP-105): rotate the world velocity into base_link.
    c, s = np.cos(yaw), np.sin(yaw)
    vx, vy, vz = (float(v) for v in linear_velocity)
    msg.twist.twist.linear.x = c * vx + s * vy
    msg.twist.twist.linear.y = -s * vx + c * vy
    msg.twist.twist.linear.z = vz
    msg.twist.twist.angular.z = float(yaw_rate)
    return msg


def tactile_msg(ns: int, positions: np.ndarray, forces: np.ndarray, links: np.ndarray) -> PointCloud2:
    points = np.empty(len(forces), dtype=CLOUD_DTYPE)
    points["x"], points["y"], points["z"] = positions[:, 0], positions[:, 1], positions[:, 2]
    points["force"] = forces
    points["link"] = links
    msg = PointCloud2()
    msg.header.stamp = ros_time(ns)
    msg.header.frame_id = "odom"
    msg.height, msg.width = 1, len(points)
    msg.fields = CLOUD_FIELDS
    msg.is_bigendian = False
    msg.point_step = CLOUD_DTYPE.itemsize
    msg.row_step = msg.point_step * len(points)
    msg.data = points.tobytes()
    msg.is_dense = True
    return msg


def cloud_points(msg: PointCloud2) -> np.ndarray:
    """The structured array of a PointCloud2 (any field layout, little-endian)."""
    kinds = {PointField.INT8: "i1", PointField.UINT8: "u1", PointField.INT16: "<i2",
             PointField.UINT16: "<u2", PointField.INT32: "<i4", PointField.UINT32: "<u4",
             PointField.FLOAT32: "<f4", PointField.FLOAT64: "<f8"}
    dtype = np.dtype({"names": [f.name for f in msg.fields],
                      "formats": [kinds[f.datatype] for f in msg.fields],
                      "offsets": [f.offset for f in msg.fields], "itemsize": msg.point_step})
    return np.frombuffer(bytes(msg.data), dtype=dtype, count=msg.width * msg.height)


def occupancy_msg(ns: int, grid: dict) -> OccupancyGrid:
    msg = OccupancyGrid()
    msg.header.stamp = ros_time(ns)
    msg.header.frame_id = "map"
    msg.info.map_load_time = ros_time(ns)
    msg.info.resolution = float(grid["resolution"])
    msg.info.width, msg.info.height = int(grid["width"]), int(grid["height"])
    origin = Pose()
    origin.position.x, origin.position.y = (float(v) for v in grid["origin"])
    origin.orientation.w = 1.0
    msg.info.origin = origin
    msg.data = np.asarray(grid["data"], dtype=np.int8).ravel().tolist()
    return msg
