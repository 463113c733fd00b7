"""/local_nav: integrates the CPG every control tick and asks the policy every policy step.

Every /joint_states tick t it answers with /joint_targets stamped t (the CPG output x of
eq. 1, clipped to the joint range). Every ``policy_period`` of sim time it first asks the
policy (cobra_local_nav.policy_registry, through cobra_local_nav.local_nav.LocalNav) for new CPG
inputs, from /odom and /waypoint (the learned policies also read /joint_states, /imu/data and
the last 1 s of /tactile), and publishes /local_nav/gait_selection. In lockstep it waits at a
policy tick until the /odom, /waypoint and (for a learned policy) /imu/data and /tactile
stamped t are in, and at every other tick with an /odom (once the planner answers them) for the
planner's /waypoint of it, so the run is deterministic whatever order the topics arrive in, and
whatever was lost on the way (the stack therefore rests at t = 0 until a goal gives the planner
a waypoint to publish).

``ros2 param set /local_nav policy <name>`` swaps the policy at the next policy step; an
unknown name, or a trained policy whose weights are missing, corrupt or mismatched, is
rejected with the reason, and the running policy stays. The CPGs run as a bank (one per gait
the policy drives: six for the Adaptors, one otherwise), and joint j follows channel j of
the gait the policy chose for it.

Faults (README "Failure behaviour"), reported on /diagnostics (cobra_common.health_ros):
- every subscription is validated (cobra_common.msg_checks): a non-finite or wrong-size
  field, unknown joint names, or a stamp that goes back or lies ahead of the clock drops the
  message with a throttled warning; nothing raises out of a callback;
- free running (realtime): when /odom or /waypoint (or, for a policy that reads them, /imu/data
  and /tactile) are missing or older than ``input_timeout`` at a policy step, the gait stops
  and the joints hold the posture measured then (status WARN, naming the inputs); the gait
  resumes at the first policy step that has them all again. It never runs on with the last action;
- lockstep: the stack waits at that tick (the sim does not step without this node's answer,
  so the robot is held); a wait past ``lockstep_warn_after`` (wall s) is WARN (stalled, naming
  the inputs), past ``lockstep_error_after`` ERROR;
- lockstep, lost messages: a /joint_states tick that comes again (the sim re-publishes a tick
  nobody answered) is answered again with the /joint_targets sent the first time, its own and
  the tick's before (what /joint_ctrl pairs it with), so a run is the same whether or not
  messages were lost.
"""

from __future__ import annotations

import collections
import math
import time

import numpy as np
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from rcl_interfaces.msg import FloatingPointRange, ParameterDescriptor, SetParametersResult
from rclpy.node import Node
from sensor_msgs.msg import Imu, JointState, PointCloud2
from std_msgs.msg import UInt8MultiArray

from cobra_common.contract import JOINT_NAMES, N_JOINTS, N_TAXELS, Topic, yaw_of
from cobra_common.health_ros import OK, WARN, Health
from cobra_common.joint_msgs import joint_answer
from cobra_common.msg_checks import BadMessage, StampGate, finite_values, joint_array, joint_order
from cobra_common.spin_ros import TICK_QOS, WAYPOINT_QOS, run
from cobra_common.tick_sync import AnswerCache, stamp_ns
from cobra_sim.ros_io import cloud_points
from cobra_local_nav.local_nav import LocalNav
from cobra_local_nav.policy_registry import PolicyError, policy_names

N = N_JOINTS
REPLAY_NS = 100_000_000 # lockstep: a stamp up to this far back is a re-published tick, not a replay


class LocalNavNode(Node):
    def __init__(self):
        super().__init__("local_nav")
        self.declare_parameter("policy", "scripted_sidewinding", ParameterDescriptor(
            description=f"local policy: one of {policy_names()}"))
        self.declare_parameter("policy_period", 0.5, ParameterDescriptor(
            description="sim seconds between policy steps", read_only=True,
            floating_point_range=[FloatingPointRange(from_value=0.02, to_value=10.0, step=0.0)]))
        self.declare_parameter("joint_range", 1.5708, ParameterDescriptor(
            description="targets are clipped to +/- this (rad)", read_only=True,
            floating_point_range=[FloatingPointRange(from_value=0.1, to_value=math.pi, step=0.0)]))
        self.declare_parameter("lockstep", True, ParameterDescriptor(
            description="wait for /odom and /waypoint stamped t at policy ticks (and the /imu/data and "
                        "/tactile stamped t that a learned policy reads)", read_only=True))
        self.declare_parameter("input_timeout", 1.0, ParameterDescriptor(
            description="free running: hold the posture when an input is older than this (sim s)",
            floating_point_range=[FloatingPointRange(from_value=0.05, to_value=60.0, step=0.0)]))
        self.lockstep = self.get_parameter("lockstep").value
        self.period_ns = int(round(self.get_parameter("policy_period").value * 1e9))
        self.core = LocalNav(self.get_parameter("policy").value, self.get_parameter("joint_range").value,
                             policy_period=self.get_parameter("policy_period").value, lockstep=self.lockstep,
                             input_timeout=self.get_parameter("input_timeout").value)
        self.add_on_set_parameters_callback(self.on_set_parameters)
        # (lockstep: the sim re-publishes the tick before the current one after it, see on_states)
        self.stamps = StampGate(backwards_tolerance_ns=REPLAY_NS if self.lockstep else 0)
        self.health = Health(self)
        self.stall = self.health.stall_clock("a tick's inputs")   # lockstep: a tick waiting for them
        self.holding = False                     # free running: the posture is held (inputs missing)
        self.answers = AnswerCache()             # lockstep: the targets each recent tick was answered with
        guard = self.health.guard
        self.pub_targets = self.create_publisher(JointState, Topic.JOINT_TARGETS, TICK_QOS)
        self.pub_gaits = self.create_publisher(UInt8MultiArray, Topic.GAIT_SELECTION, TICK_QOS)
        self.create_subscription(JointState, Topic.JOINT_STATES, guard(Topic.JOINT_STATES, self.on_states), TICK_QOS)
        self.create_subscription(Odometry, Topic.ODOM, guard(Topic.ODOM, self.on_odom), TICK_QOS)
        self.create_subscription(PoseStamped, Topic.WAYPOINT, guard(Topic.WAYPOINT, self.on_waypoint), WAYPOINT_QOS)
        # Touch and IMU for the learned policies (the Adaptors read the last 1 s of taxels);
        # the scripted policies steer from /odom and /waypoint alone. Kept serialized (raw=True:
        # no deserialization at 100 Hz and 50 Hz while a scripted policy runs), parsed and keyed
        # by stamp while a learned one does (rclpy.serialization), so that a policy step at t
        # reads the IMU and the taxels stamped t, whichever topic's message came in first.
        self.raw = {"imu": collections.deque(maxlen=20), "tactile": collections.deque(maxlen=80)}
        self.create_subscription(PointCloud2, Topic.TACTILE, guard(Topic.TACTILE, lambda data: self.on_sensor("tactile", data)),
                                 TICK_QOS, raw=True)
        self.create_subscription(Imu, Topic.IMU, guard(Topic.IMU, lambda data: self.on_sensor("imu", data)),
                                 TICK_QOS, raw=True)
        self.health.wall_timer(0.5, self.watchdog)
        self.get_logger().info(f"policy {self.core.policy_name}, policy step {self.period_ns / 1e9} s, "
                               f"{'lockstep' if self.lockstep else 'free running'}")

    # ---------------------------------------------------------------- parameters
    def on_set_parameters(self, params) -> SetParametersResult:
        for p in params:
            if p.name == "policy":
                try:
                    self.core.swap(p.value)
                except PolicyError as exc:
                    self.get_logger().warn(f"policy swap to {p.value!r} rejected: {exc}")
                    return SetParametersResult(successful=False, reason=str(exc))
        for p in params:
            if p.name == "input_timeout":
                self.core.input_timeout = float(p.value)
        return SetParametersResult(successful=True)

    # ---------------------------------------------------------------- messages
    def on_sensor(self, topic: str, data: bytes) -> None:
        self.raw[topic].append(data)
        if self.core.reads_state:
            self.parse_sensors()
            self.try_tick()                      # a policy step may be waiting for it

    def parse_sensors(self) -> None:
        """Parse the serialized IMU and tactile messages into the stamp-keyed stores (the last
        64 stamps each); a malformed one is dropped with a warning."""
        from rclpy.serialization import deserialize_message
        for topic, kind in (("imu", Imu), ("tactile", PointCloud2)):
            while self.raw[topic]:
                try:
                    msg = deserialize_message(self.raw[topic].popleft(), kind)
                    if topic == "imu":
                        q = msg.orientation
                        value = np.array([q.w, q.x, q.y, q.z])
                    else:
                        points = cloud_points(msg)
                        value = np.stack([np.asarray(points[k], np.float32) for k in ("x", "y", "z", "force")], -1)
                except Exception as exc:         # noqa: BLE001  a node never dies of a bad message
                    self.health.drop(BadMessage("/imu/data" if topic == "imu" else "/tactile", "data",
                                                f"unreadable ({exc})"))
                    continue
                name = "/imu/data" if topic == "imu" else "/tactile"
                if value.shape != ((4,) if topic == "imu" else (N_TAXELS, 4)) or not np.all(np.isfinite(value)):
                    self.health.drop(BadMessage(name, "orientation" if topic == "imu" else "force",
                                                "expected a finite orientation" if topic == "imu"
                                                else f"expected {N_TAXELS} finite points and forces"))
                    continue
                try:
                    ns = self.stamps.check(name, stamp_ns(msg.header.stamp), self.clock_ns())
                except BadMessage as exc:
                    self.health.drop(exc)
                    continue
                self.core.put(topic, ns, value)

    def clock_ns(self) -> int:
        return self.get_clock().now().nanoseconds

    def on_odom(self, msg: Odometry) -> None:
        p = msg.pose.pose
        finite_values("/odom", **{"pose.position.x": p.position.x, "pose.position.y": p.position.y,
                                  "pose.position.z": p.position.z, "pose.orientation.z": p.orientation.z,
                                  "pose.orientation.w": p.orientation.w})
        ns = self.stamps.check("/odom", stamp_ns(msg.header.stamp), self.clock_ns())
        self.core.put("odom", ns, (p.position.x, p.position.y, p.position.z, yaw_of(p.orientation)))
        self.try_tick()

    def on_waypoint(self, msg: PoseStamped) -> None:
        p, q = msg.pose.position, msg.pose.orientation
        finite_values("/waypoint", **{"pose.position.x": p.x, "pose.position.y": p.y,
                                      "pose.orientation.z": q.z, "pose.orientation.w": q.w})
        ns = self.stamps.check("/waypoint", stamp_ns(msg.header.stamp), self.clock_ns())
        self.core.put("waypoint", ns, (p.x, p.y, yaw_of(q)))
        self.try_tick()

    def on_states(self, msg: JointState) -> None:
        order = joint_order("/joint_states", msg.name, JOINT_NAMES)
        position = joint_array("/joint_states", "position", msg.position, order, N)
        # (the sim's /clock of t follows its /joint_states of t: within the 1 s that the gate allows)
        ns = self.stamps.check("/joint_states", stamp_ns(msg.header.stamp), self.clock_ns())
        # Lockstep: a tick that comes again (the sim re-publishes the tick before and the current
        # one when nobody answered) means that answers were lost: the last two (what /joint_ctrl
        # pairs the current tick with) go out again as they were first sent.
        if self.core.comes_again(ns):
            for again in self.answers.upto(ns, 2):
                self.pub_targets.publish(again)
        self.core.put("states", ns, position)
        self.try_tick()

    def try_tick(self) -> None:
        """Hand the inputs to the core and publish every tick it answers (LocalNav.update: the
        pairing, waits and holds are the core's)."""
        if self.core.reads_state:
            self.parse_sensors()
        answers, wait = self.core.update()
        now = time.monotonic()
        if answers and self.stall.since is not None:
            self.stall.done(now)
            self.health.report_stall(self.stall, now)
        for a in answers:
            if a.selection is not None or a.holding:
                self.policy_status(a)
            out = joint_answer(a.ns, "position", a.targets)
            self.pub_targets.publish(out)
            if self.lockstep:
                self.answers.put(a.ns, out)
        if wait is not None:
            self.stall.wait(wait.what, now)
            if wait.policy_step:
                self.get_logger().info(
                    f"policy step waits for {wait.what} (a goal must be set, and /cobra_sim's odom_rate and "
                    "tactile_rate must put an /odom and a /tactile on every policy step)", throttle_duration_sec=10.0)

    def policy_status(self, a) -> None:
        """A policy tick's health and messages: holding the posture (free running, inputs
        missing), or the gait selection published, back to OK after a hold."""
        if a.holding:
            self.holding = True
            self.health.set(WARN, f"holding the posture: no fresh {' and '.join(a.holding)}")
            return
        if self.holding or self.health.level != OK:
            self.holding = False
            self.health.set(OK, f"running {self.core.policy_name}")
        if a.swapped is not None:
            self.get_logger().info(f"policy {a.swapped[0]} -> {a.swapped[1]} at t={a.ns / 1e9:.2f} s")
        self.pub_gaits.publish(UInt8MultiArray(data=[int(v) for v in a.selection]))

    def watchdog(self) -> None:
        """Lockstep: a policy step that has waited past lockstep_warn_after is reported (WARN,
        then ERROR), naming the inputs it waits for."""
        if self.stall.since is not None:
            self.health.report_stall(self.stall, time.monotonic())


def main():
    run(LocalNavNode, "local_nav", (PolicyError, ValueError))


if __name__ == "__main__":
    main()
