"""/planner: A* on the /map block grid, then the waypoint the robot is steering to.

Subscribes /map (transient local), /odom and /goal_pose; publishes /plan (transient local),
/waypoint and /navigation/status. Once a goal is in, it answers every /odom stamped t with the
current /waypoint stamped t (what /local_nav waits for in lockstep), advancing when the robot
comes within ``waypoint_tolerance``. A goal it cannot plan to gives an ERROR status with the
reason; the node keeps running and the robot holds where it is.
"""

from __future__ import annotations

import math

from diagnostic_msgs.msg import DiagnosticStatus, KeyValue
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid, Odometry, Path
from rcl_interfaces.msg import FloatingPointRange, ParameterDescriptor
from rclpy.node import Node

from cobra_joint_ctrl.spin_ros import TICK_QOS, LATCHED_QOS, run
from cobra_planner.grid_astar import NoPath
from cobra_planner.waypoints import Grid, WaypointPlan



def _range(desc, lo, hi):
    return ParameterDescriptor(description=desc, floating_point_range=[
        FloatingPointRange(from_value=lo, to_value=hi, step=0.0)])


def yaw_quaternion(yaw: float):
    return math.sin(yaw / 2), math.cos(yaw / 2)


class PlannerNode(Node):
    def __init__(self):
        super().__init__("planner")
        self.declare_parameter("waypoint_tolerance", 1.0, _range("advance within this distance (m)", 0.05, 10.0))
        self.declare_parameter("goal_tolerance", 0.5, _range("goal reached within this distance (m)", 0.05, 10.0))
        self.grid = None
        self.plan = None
        self.hold = None               # (x, y) to hold at after a failure or at the goal
        self.status = None
        self.pub_plan = self.create_publisher(Path, "/plan", LATCHED_QOS)
        self.pub_waypoint = self.create_publisher(PoseStamped, "/waypoint", TICK_QOS)
        self.pub_status = self.create_publisher(DiagnosticStatus, "/navigation/status", TICK_QOS)
        self.create_subscription(OccupancyGrid, "/map", self.on_map, LATCHED_QOS)
        self.create_subscription(Odometry, "/odom", self.on_odom, TICK_QOS)
        self.create_subscription(PoseStamped, "/goal_pose", self.on_goal, TICK_QOS)
        self.odom = None
        self.last_odom = None
        self.goal = None
        self.last_status_ns = -1

    def on_map(self, msg: OccupancyGrid) -> None:
        info = msg.info
        if info.width * info.height != len(msg.data) or info.resolution <= 0:
            self.get_logger().error("/map: data size does not match width x height; ignored")
            return
        self.grid = Grid.from_occupancy(info.resolution, (info.origin.position.x, info.origin.position.y),
                                        info.width, info.height, msg.data)
        self.get_logger().info(f"map {info.width}x{info.height} blocks of {info.resolution} m")
        if self.goal is not None:
            self.replan()

    def on_goal(self, msg: PoseStamped) -> None:
        p, q = msg.pose.position, msg.pose.orientation
        if not all(math.isfinite(v) for v in (p.x, p.y, q.z, q.w)):
            self.report(DiagnosticStatus.ERROR, "failed: goal pose is not finite", "invalid_goal")
            return
        self.goal = (p.x, p.y, math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z)))
        self.replan()
        if self.last_odom is not None:
            self.on_odom(self.last_odom)      # answer the newest /odom at once (lockstep waits for it)

    def replan(self) -> None:
        if self.grid is None or self.odom is None:
            self.report(DiagnosticStatus.WARN, "planning: waiting for /map and /odom", "waiting")
            return
        x, y = self.odom
        try:
            self.plan = WaypointPlan(self.grid, (x, y), self.goal[:2], self.goal[2],
                                     self.get_parameter("waypoint_tolerance").value,
                                     self.get_parameter("goal_tolerance").value)
        except NoPath as exc:
            self.plan, self.hold = None, (x, y)
            self.report(DiagnosticStatus.ERROR, f"failed: {exc}", "no_path")
            return
        self.hold = None
        path = Path()
        path.header.frame_id = "map"
        path.header.stamp = self.get_clock().now().to_msg()
        for wx, wy, wyaw in self.plan.waypoints:
            pose = PoseStamped()
            pose.header.frame_id = "map"
            pose.pose.position.x, pose.pose.position.y = wx, wy
            pose.pose.orientation.z, pose.pose.orientation.w = yaw_quaternion(wyaw)
            path.poses.append(pose)
        self.pub_plan.publish(path)
        self.report(DiagnosticStatus.OK, f"planning: {len(self.plan.waypoints)} waypoints", "planned")

    def on_odom(self, msg: Odometry) -> None:
        p = msg.pose.pose.position
        self.odom = (p.x, p.y)
        self.last_odom = msg
        if self.goal is None:
            return
        if self.plan is None and self.hold is None:
            self.replan()
        out = PoseStamped()
        out.header = msg.header
        out.header.frame_id = "map"
        if self.plan is not None:
            reached = self.plan.update(p.x, p.y)
            wx, wy, wyaw = self.plan.current
            k, n = self.plan.index + 1, len(self.plan.waypoints)
            left = self.plan.distance_left(p.x, p.y)
            if reached:
                self.status_every(msg, DiagnosticStatus.OK, "goal reached", "reached", k, n, left)
            else:
                self.status_every(msg, DiagnosticStatus.OK, f"following {k}/{n}", "following", k, n, left)
        else:
            (wx, wy), wyaw = self.hold, 0.0
        out.pose.position.x, out.pose.position.y = wx, wy
        out.pose.orientation.z, out.pose.orientation.w = yaw_quaternion(wyaw)
        self.pub_waypoint.publish(out)

    def status_every(self, msg, level, text, code, k, n, left) -> None:
        """Status on change, and once a second of sim time."""
        ns = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
        if text != self.status or ns - self.last_status_ns >= 1_000_000_000:
            self.last_status_ns = ns
            self.report(level, text, code, progress=f"{k}/{n}", distance_left=f"{left:.2f}")

    def report(self, level, message, code, **values) -> None:
        self.status = message
        status = DiagnosticStatus(level=level, name="planner", message=message, hardware_id="cobra")
        status.values = [KeyValue(key="error_code", value=code)] + [
            KeyValue(key=k, value=str(v)) for k, v in values.items()]
        self.pub_status.publish(status)
        if level == DiagnosticStatus.ERROR:
            self.get_logger().error(message)


def main():
    run(PlannerNode, "planner", (ValueError,))


if __name__ == "__main__":
    main()
