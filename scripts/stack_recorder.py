"""run_stack.py --record: the contract topics into a rosbag2 bag (MCAP), as they come off the wire."""

from __future__ import annotations

import collections
import time
from pathlib import Path

from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy

from cobra_joint_ctrl.spin_ros import LATCHED_QOS


# Every topic of the interface contract (BRIEF §3), for --record.
CONTRACT_TOPICS = {
    "/clock": "rosgraph_msgs/msg/Clock", "/joint_states": "sensor_msgs/msg/JointState",
    "/imu/data": "sensor_msgs/msg/Imu", "/tactile": "sensor_msgs/msg/PointCloud2", "/odom": "nav_msgs/msg/Odometry",
    "/map": "nav_msgs/msg/OccupancyGrid", "/goal_pose": "geometry_msgs/msg/PoseStamped", "/plan": "nav_msgs/msg/Path",
    "/waypoint": "geometry_msgs/msg/PoseStamped", "/navigation/status": "diagnostic_msgs/msg/DiagnosticStatus",
    "/joint_targets": "sensor_msgs/msg/JointState", "/joint_commands": "sensor_msgs/msg/JointState",
    "/local_nav/gait_selection": "std_msgs/msg/UInt8MultiArray"}


class BagRecorder:
    """Writes the contract topics to a rosbag2 bag with MCAP storage (rosbags), as serialized
    CDR straight from the wire; ros2 bag, PlotJuggler and Foxglove open it."""

    def __init__(self, node: Node, path: Path):
        import importlib
        from rosbags.rosbag2 import StoragePlugin, Writer
        from rosbags.typesys import Stores, get_typestore
        self.writer = Writer(path, version=9, storage_plugin=StoragePlugin.MCAP)
        self.writer.open()
        store = get_typestore(Stores.ROS2_JAZZY)
        self.count = collections.Counter()
        for topic, kind in CONTRACT_TOPICS.items():
            latched = topic in ("/map", "/plan")
            conn = self.writer.add_connection(topic, kind, typestore=store)
            pkg, sub, name = kind.split("/")
            cls = getattr(importlib.import_module(f"{pkg}.{sub}"), name)
            node.create_subscription(cls, topic, lambda data, c=conn, t=topic: self.write(c, t, data),
                                     LATCHED_QOS if latched else QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE),
                                     raw=True)

    def write(self, conn, topic, data: bytes) -> None:
        self.writer.write(conn, time.time_ns(), data)
        self.count[topic] += 1

    def close(self) -> None:
        self.writer.close()
