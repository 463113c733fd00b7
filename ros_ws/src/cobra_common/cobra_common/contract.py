"""The interface contract's numbers and names, derived from the robot model (config/robot.yaml).

robot.yaml is the one description of COBRA: cobra_sim builds the MuJoCo model from it (MjSpec)
and every other package reads the contract from here, so a model with another number of links
or taxels changes the contract in one place (BRIEF.md §3; docs/the_ros_2_stack.md).

- ``N_LINKS`` links, head to tail, and ``N_JOINTS = N_LINKS - 1`` joints between them,
  named ``joint_1`` .. ``joint_<N_JOINTS>`` head to tail (/joint_states, /joint_targets,
  /joint_commands carry them in that order);
- ``N_TAXELS`` taxels, the points of /tactile in taxel-id order;
- the frames: ``map`` -> ``odom`` -> ``base_link``;
- the topics: ``Topic``'s names and ``TOPIC_TYPES`` (BRIEF.md §3's table, name -> message type),
  which every node, the recorder and the live view use instead of typing a name again;
- one yaw-from-quaternion, for the orientation of a message (a rotation about z;
  REP-103: x forward, z up, yaw counter-clockwise).

ROS-free: cores import it as well as nodes. The QoS of each topic is ROS's side of the
contract and lives with the spin loop (cobra_common.spin_ros).
"""

from __future__ import annotations

import math
from pathlib import Path

import yaml

from cobra_common.share import share_file

MAP_FRAME, ODOM_FRAME, BASE_FRAME = "map", "odom", "base_link"


class Topic:
    """The contract's topic names (BRIEF.md §3; their QoS: cobra_common.spin_ros)."""
    CLOCK = "/clock"
    JOINT_STATES = "/joint_states"
    IMU = "/imu/data"
    TACTILE = "/tactile"
    ODOM = "/odom"
    MAP = "/map"
    GOAL = "/goal_pose"
    PLAN = "/plan"
    WAYPOINT = "/waypoint"
    NAV_STATUS = "/navigation/status"
    JOINT_TARGETS = "/joint_targets"
    JOINT_COMMANDS = "/joint_commands"
    GAIT_SELECTION = "/local_nav/gait_selection"
    DIAGNOSTICS = "/diagnostics"          # every node's health (not in §3's table: ROS's own)


# Every topic of BRIEF.md §3's table and its message type (what --record keeps in a bag).
TOPIC_TYPES = {
    Topic.CLOCK: "rosgraph_msgs/msg/Clock", Topic.JOINT_STATES: "sensor_msgs/msg/JointState",
    Topic.IMU: "sensor_msgs/msg/Imu", Topic.TACTILE: "sensor_msgs/msg/PointCloud2", Topic.ODOM: "nav_msgs/msg/Odometry",
    Topic.MAP: "nav_msgs/msg/OccupancyGrid", Topic.GOAL: "geometry_msgs/msg/PoseStamped", Topic.PLAN: "nav_msgs/msg/Path",
    Topic.WAYPOINT: "geometry_msgs/msg/PoseStamped", Topic.NAV_STATUS: "diagnostic_msgs/msg/DiagnosticStatus",
    Topic.JOINT_TARGETS: "sensor_msgs/msg/JointState", Topic.JOINT_COMMANDS: "sensor_msgs/msg/JointState",
    Topic.GAIT_SELECTION: "std_msgs/msg/UInt8MultiArray"}


def robot_yaml() -> Path:
    """The robot model's YAML as installed with cobra_common (share/cobra_common/config)."""
    return share_file("cobra_common", "config", "robot.yaml")


def _counts(path: Path) -> tuple[int, int]:
    """(links, taxels) of a robot YAML; the full check of the file is cobra_sim.params'."""
    data = yaml.safe_load(Path(path).read_text())
    try:
        links, taxels = data["robot"]["n_links"], data["tactile"]["n_taxels"]
    except (KeyError, TypeError) as err:
        raise ValueError(f"{path}: robot.n_links and tactile.n_taxels are the contract's counts; {err!r} missing")
    for key, value, low in (("robot.n_links", links, 2), ("tactile.n_taxels", taxels, 0)):
        if not (isinstance(value, int) and not isinstance(value, bool) and value >= low):
            raise ValueError(f"{path}: {key} must be an integer >= {low}, got {value!r}")
    return links, taxels


def joint_name(j: int) -> str:
    """The name of joint index j (0: the joint behind the head link)."""
    return f"joint_{j + 1}"


def joint_names(n_joints: int) -> list[str]:
    """The joints' names, head to tail: joint_1 .. joint_<n_joints>."""
    return [joint_name(j) for j in range(n_joints)]


N_LINKS, N_TAXELS = _counts(robot_yaml())
N_JOINTS = N_LINKS - 1
JOINT_NAMES = joint_names(N_JOINTS)


def yaw_from_quaternion(w: float, x: float, y: float, z: float) -> float:
    """The yaw (rad, about z) of the unit quaternion (w, x, y, z): its ZYX Euler angle."""
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


def yaw_of(q) -> float:
    """The yaw of a geometry_msgs/Quaternion (anything with w, x, y, z)."""
    return yaw_from_quaternion(q.w, q.x, q.y, q.z)
