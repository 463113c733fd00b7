"""/planner: the thin ROS wrapper of cobra_planner.navigator.

Subscribes /map (transient local), /odom and /goal_pose; publishes /plan (transient local:
the whole path, with the heading along it), /waypoint and /navigation/status
(diagnostic_msgs/DiagnosticStatus: level OK/WARN/ERROR, a readable message, values
error_code, progress k/N, distance_left, replans). Once a goal is in, it answers every /odom
stamped t with the /waypoint stamped t (what /local_nav waits for in lockstep). The status is
published when it changes and once a second of sim time (of wall time while no /odom is answered). Bad messages are dropped with a
warning; a goal that cannot be reached gives ERROR and the robot holds; the node keeps running.

A /goal_pose that is not finite or not in the "map" frame is refused at the subscription: its
reason goes on /navigation/status (WARN, error_code 213) and the current goal stays. In
lockstep an /odom that comes again (the sim re-publishes a tick nobody answered: the /waypoint
was lost) is answered with the /waypoint sent the first time, not planned again, so a run is
the same whether or not messages were lost.

Faults (README "Failure behaviour"): every subscription is validated
(cobra_common.msg_checks; nothing raises out of a callback, and the drops are counted
on /diagnostics); a goal in a wall or out of the map is ERROR with its PlanError code; no
/odom for ``odom_timeout`` (wall s) while a goal is active is ERROR "localization lost"
(code 214): no waypoint goes out meanwhile, so /local_nav holds, and the status recovers
with the next /odom.
"""

from __future__ import annotations

import dataclasses
import math
import time

from diagnostic_msgs.msg import DiagnosticStatus, KeyValue
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid, Odometry, Path
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor, SetParametersResult
from rclpy.node import Node

from cobra_common.contract import Topic, yaw_of
from cobra_common.health_ros import Health
from cobra_common.msg_checks import BadMessage, StampGate, finite_values
from cobra_common.spin_ros import LATCHED_QOS, TICK_QOS, WAYPOINT_QOS, run
from cobra_common.tick_sync import stamp_ns
from cobra_planner.costmap import Costmap
from cobra_planner.grid_astar import PlanError
from cobra_planner.navigator import ERROR, OK, PARAMETERS, NavConfig, Navigator

LEVELS = {OK: DiagnosticStatus.OK, "WARN": DiagnosticStatus.WARN, ERROR: DiagnosticStatus.ERROR}
NODE_PARAMETERS = {   # the node's own (not NavConfig's): name -> (default, description, range)
    "odom_timeout": (2.0, "wall s without /odom, while a goal is active, that mean localization is lost",
                     (0.3, 600.0)),
}


def _descriptor(name: str) -> ParameterDescriptor:
    desc, rng, dynamic = PARAMETERS[name] if name in PARAMETERS else (*NODE_PARAMETERS[name][1:], True)
    d = ParameterDescriptor(description=desc, read_only=not dynamic)
    if isinstance(rng, tuple) and isinstance(rng[0], int):
        d.integer_range = [IntegerRange(from_value=rng[0], to_value=rng[1], step=1)]
    elif isinstance(rng, tuple):
        d.floating_point_range = [FloatingPointRange(from_value=float(rng[0]), to_value=float(rng[1]), step=0.0)]
    return d


def pose(stamp, x, y, yaw) -> PoseStamped:
    out = PoseStamped()
    out.header.stamp, out.header.frame_id = stamp, "map"
    out.pose.position.x, out.pose.position.y = float(x), float(y)
    out.pose.orientation.z, out.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
    return out


class PlannerNode(Node):
    def __init__(self):
        super().__init__("planner")
        defaults = NavConfig()
        for name in PARAMETERS:
            self.declare_parameter(name, getattr(defaults, name), _descriptor(name))
        self.nav = Navigator(NavConfig(**{n: self.get_parameter(n).value for n in PARAMETERS}))
        for name, (default, _, _) in NODE_PARAMETERS.items():
            self.declare_parameter(name, default, _descriptor(name))
        self.add_on_set_parameters_callback(self.on_set_parameters)
        self.health = Health(self)
        self.stamps = StampGate()
        self.pub_plan = self.create_publisher(Path, Topic.PLAN, LATCHED_QOS)
        self.pub_waypoint = self.create_publisher(PoseStamped, Topic.WAYPOINT, WAYPOINT_QOS)
        self.pub_status = self.create_publisher(DiagnosticStatus, Topic.NAV_STATUS, TICK_QOS)
        guard = self.health.guard
        self.create_subscription(OccupancyGrid, Topic.MAP, guard(Topic.MAP, self.on_map), LATCHED_QOS)
        self.create_subscription(Odometry, Topic.ODOM, guard(Topic.ODOM, self.on_odom), TICK_QOS)
        self.create_subscription(PoseStamped, Topic.GOAL, guard(Topic.GOAL, self.on_goal), TICK_QOS)
        self.health.wall_timer(0.5, self.watchdog)
        self.odom_wall = None                 # monotonic time of the last /odom
        self.last_odom = None
        self.answered = None                  # (stamp, /waypoint or None) of the last /odom answered
        self.route = None                     # the route last published on /plan
        self.last_status = None
        self.last_status_ns = -1
        self.status_msg, self.status_wall = None, 0.0    # the last status sent, and when (monotonic)

    def on_set_parameters(self, params) -> SetParametersResult:
        try:
            config = dataclasses.replace(self.nav.config, **{p.name: p.value for p in params if p.name in PARAMETERS})
        except (TypeError, ValueError) as exc:
            return SetParametersResult(successful=False, reason=str(exc))
        self.nav.config = config
        return SetParametersResult(successful=True)

    # ---------------------------------------------------------------- messages
    def on_map(self, msg: OccupancyGrid) -> None:
        info = msg.info
        try:
            costmap = Costmap.from_occupancy(info.resolution, (info.origin.position.x, info.origin.position.y),
                                             info.width, info.height, msg.data)
        except ValueError as exc:             # dropped, counted, and said at most every 5 s (Health)
            raise BadMessage("/map", "data", str(exc)) from None
        self.get_logger().info(f"map {info.width}x{info.height} cells of {info.resolution} m")
        self.after(self.nav.set_map(costmap), stamp_ns(msg.header.stamp))
        if self.answered is not None and self.answered[1] is None and self.last_odom is not None:
            # The newest /odom went unanswered for want of a map (a goal before the map): answer
            # it now, with the first waypoint of the plan (lockstep waits for it).
            self.answered = None
            self.on_odom(self.last_odom)

    def on_goal(self, msg: PoseStamped) -> None:
        p, q = msg.pose.position, msg.pose.orientation
        try:
            if msg.header.frame_id != "map":
                raise BadMessage("/goal_pose", "header.frame_id", f"expected 'map', got {msg.header.frame_id!r}")
            finite_values("/goal_pose", **{"pose.position.x": p.x, "pose.position.y": p.y,
                                           "pose.orientation.z": q.z, "pose.orientation.w": q.w})
        except BadMessage as exc:             # refused: said on /navigation/status, the goal stays
            out = DiagnosticStatus(level=DiagnosticStatus.WARN, name="planner", hardware_id="cobra",
                                   message=f"refused a goal ({exc.field}: {exc.why}); the current goal stays",
                                   values=[KeyValue(key="error_code", value=str(int(PlanError.INVALID_GOAL)))])
            self.pub_status.publish(out)
            self.last_status = None           # the current status goes out again with the next /odom
            raise                             # (counted and logged by Health.guard)
        self.get_logger().info(f"goal ({p.x:.2f}, {p.y:.2f})")
        self.after(self.nav.set_goal(p.x, p.y, yaw_of(msg.pose.orientation)), stamp_ns(msg.header.stamp))
        self.answered = None                  # a new goal: the newest /odom gets a new answer
        if self.last_odom is not None:
            self.on_odom(self.last_odom)      # answer the newest /odom at once (lockstep waits for it)

    def on_odom(self, msg: Odometry) -> None:
        p = msg.pose.pose
        finite_values("/odom", **{"pose.position.x": p.position.x, "pose.position.y": p.position.y,
                                  "pose.orientation.z": p.orientation.z, "pose.orientation.w": p.orientation.w})
        ns = stamp_ns(msg.header.stamp)
        if msg is not self.last_odom:         # (on_goal answers the last one again)
            self.stamps.check("/odom", ns, self.get_clock().now().nanoseconds)
        self.odom_wall = time.monotonic()
        if self.answered is not None and self.answered[0] == ns:
            if self.answered[1] is not None:  # the tick came again: its /waypoint was lost
                self.pub_waypoint.publish(self.answered[1])
            return
        self.last_odom = msg
        waypoint, status = self.nav.update(p.position.x, p.position.y, yaw_of(p.orientation))
        out = None if waypoint is None else pose(msg.header.stamp, *waypoint)
        self.answered = (ns, out)
        if out is None:
            return
        self.after(status, ns)
        self.pub_waypoint.publish(out)

    def watchdog(self) -> None:
        """Localization lost: no /odom for odom_timeout (wall s) while a goal is active. And
        the status again once a second of wall time when nothing else sent it (before a goal
        no /odom is answered; a late subscriber, or a supervisor after a restart, still hears it)."""
        if self.status_msg is not None and time.monotonic() - self.status_wall >= 1.0:
            self.pub_status.publish(self.status_msg)
            self.status_wall = time.monotonic()
        if self.odom_wall is None or self.nav.goal is None:
            return
        timeout = self.get_parameter("odom_timeout").value
        if time.monotonic() - self.odom_wall >= timeout:
            self.after(self.nav.localization_lost(timeout), self.last_status_ns)

    # ---------------------------------------------------------------- outputs
    def after(self, status, ns: int) -> None:
        """Publish a new route on /plan, and the status when it changed or a second went by."""
        route = self.nav.route
        if route is not None and route is not self.route:
            self.route = route
            path = Path()
            path.header.frame_id = "map"
            path.header.stamp = self.get_clock().now().to_msg()
            stamp = path.header.stamp
            heads = [math.atan2(b[1] - a[1], b[0] - a[0]) for a, b in zip(route.path[:-1], route.path[1:])]
            heads.append(route.waypoints[-1, 2])
            path.poses = [pose(stamp, x, y, yaw) for (x, y), yaw in zip(route.path, heads)]
            self.pub_plan.publish(path)
        key = (status.level, status.message)
        changed = key != self.last_status
        if changed or ns - self.last_status_ns >= 1_000_000_000:
            self.last_status, self.last_status_ns = key, ns
            out = DiagnosticStatus(level=LEVELS[status.level], name="planner", message=status.message,
                                   hardware_id="cobra")
            out.values = [KeyValue(key="error_code", value=str(int(status.code)))] + [
                KeyValue(key=k, value=str(v)) for k, v in status.values.items()]
            if self.nav.goal is not None:        # which goal this is about (a goal's outcome can
                out.values += [KeyValue(key="goal_x", value=repr(float(self.nav.goal[0]))),   # come after
                               KeyValue(key="goal_y", value=repr(float(self.nav.goal[1])))]   # the next goal)
            self.pub_status.publish(out)
            self.status_msg, self.status_wall = out, time.monotonic()
            if changed and status.level == ERROR:
                self.get_logger().error(status.message)
            elif changed:
                self.get_logger().info(status.message)


def main():
    run(PlannerNode, "planner", (ValueError,))


if __name__ == "__main__":
    main()
