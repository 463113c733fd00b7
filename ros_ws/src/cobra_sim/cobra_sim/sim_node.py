"""/cobra_sim: steps MuJoCo (cobra_sim.core) and publishes the robot's sensors, around its
ROS-free schedule (cobra_sim.stepper.SimStepper: when to step, what each tick publishes).

Publishes /clock, /joint_states and /imu/data every control tick, /tactile at the tactile rate
(50 Hz), /odom at ``odom_rate`` (20 Hz: the planner and the policy step need no more), and /map
once (transient local: the traversability grid of cobra_sim.traversability). Applies the efforts of /joint_commands.

Modes (parameter ``mode``):
- ``lockstep``: tick t is published, then the sim waits until /joint_commands stamped t arrive,
  applies them and steps. With /clock, the whole chain is deterministic.
- ``realtime``: a wall timer steps at ``real_time_factor`` x real time with the latest command
  held (zero-order hold). A command older than 50 ms of sim time is stale: the joints hold
  their position (a PID of cobra_joint_ctrl on the posture they had), and the node says so.

Faults (README "Failure behaviour"), reported on /diagnostics (cobra_common.health_ros):
- a /joint_commands message with a wrong-size or infinite effort, unknown joint names, or a
  stamp ahead of the sim's clock is dropped with a throttled warning (joints given by name in
  another order are reordered; NaN means "no torque" on that joint); in lockstep the tick
  keeps waiting for a valid command stamped t;
- a diverging simulation (NaN, or |qacc| above robot.yaml's simulation.max_qacc) is put back
  at rest in its last safe state (cobra_sim.core), counted (``divergences``), reported as
  WARN, and the run goes on; sim time never runs back.
Parameters that are fixed once the world is built are read-only; setting one is refused.
"""

from __future__ import annotations

import math
import time

import numpy as np
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor
from rclpy.node import Node
from nav_msgs.msg import OccupancyGrid, Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Imu, JointState, PointCloud2

from cobra_common.contract import Topic
from cobra_common.health_ros import OK, WARN, Health
from cobra_common.msg_checks import BadMessage, joint_array, joint_order
from cobra_common.spin_ros import TICK_QOS, LATCHED_QOS, run
from cobra_common.tick_sync import stamp_ns
from cobra_joint_ctrl.pid import JointPID, load_gains
from cobra_sim import ros_io
from cobra_sim.core import CobraSim
from cobra_sim.stepper import SimStepper
from cobra_sim.params import ParamError, load_robot_params
from cobra_sim.worlds import make_world

LATENCY_WINDOW = 100_000  # ticks whose latency the run's statistics cover (1000 s at 100 Hz)



def _float(desc, lo, hi, read_only=True):
    return ParameterDescriptor(description=desc, read_only=read_only, floating_point_range=[FloatingPointRange(
        from_value=float(lo), to_value=float(hi), step=0.0)])


def _int(desc, lo, hi):
    return ParameterDescriptor(description=desc, read_only=True,
                               integer_range=[IntegerRange(from_value=lo, to_value=hi, step=1)])


class SimNode(Node):
    def stats(self) -> dict:
        """Timing of the run so far (scripts/bench.py stack reads it from the log at exit)."""
        n = min(self.latency_count, LATENCY_WINDOW)                 # the last LATENCY_WINDOW ticks
        lat = self.latencies_ms[:n] if n else np.full(1, np.nan)
        ticks = self.stepper.ticks
        return {"mode": self.mode, "ticks": ticks, "late_ticks": self.late_ticks,
                "deadline_miss_ratio": self.late_ticks / max(ticks, 1),
                "latency_ms_p50": float(np.percentile(lat, 50)), "latency_ms_p99": float(np.percentile(lat, 99)),
                "bad_commands": self.bad_commands, "republished_ticks": self.republished,
                **(self.stall.counters(time.monotonic()) if self.mode == "lockstep" else {})}

    def record_latency(self, sent: float) -> None:
        self.latencies_ms[self.latency_count % LATENCY_WINDOW] = (time.monotonic() - sent) * 1e3
        self.latency_count += 1

    def destroy_node(self):
        import json
        self.get_logger().info("STACK_STATS " + json.dumps(self.stats()))
        super().destroy_node()


    def __init__(self):
        super().__init__("cobra_sim")
        dp = self.declare_parameter
        dp("world", "cave", ParameterDescriptor(description="'cave' or 'terrain'", read_only=True))
        dp("cave_seed", 0, _int("cave layout seed", 0, 2**31 - 1))
        dp("terrain", "T1", ParameterDescriptor(description="terrain preset T1..T8", read_only=True))
        dp("terrain_seed", 0, _int("terrain seed", 0, 2**31 - 1))
        dp("start_x", math.nan, ParameterDescriptor(description="start CoM x (m); NaN: world default",
                                                        read_only=True))
        dp("start_y", math.nan, ParameterDescriptor(description="start CoM y (m); NaN: world default",
                                                        read_only=True))
        dp("start_yaw", 0.0, _float("start heading (rad)", -math.pi, math.pi))
        dp("mode", "lockstep", ParameterDescriptor(description="'lockstep' or 'realtime'", read_only=True))
        dp("real_time_factor", 1.0, _float("realtime mode: sim seconds per wall second", 0.01, 100.0))
        dp("physics_dt", 0.002, _float("physics step (s)", 1e-4, 0.02))
        dp("control_rate", 100.0, _float("control tick (Hz)", 1.0, 1000.0))
        dp("tactile_rate", 50.0, _float("/tactile rate (Hz)", 0.1, 1000.0))
        dp("odom_rate", 20.0, _float("/odom rate (Hz); must divide the control rate", 0.1, 1000.0))
        dp("viewer", False, ParameterDescriptor(description="open MuJoCo's passive viewer (needs a display)",
                                                read_only=True))
        robot = load_robot_params()
        dp("max_qacc", float(robot.simulation["max_qacc"]), _float(
            "a tick with |qacc| above this (rad/s² or m/s²) counts as diverged (default: robot.yaml's)", 10.0, 1e9))
        g = lambda name: self.get_parameter(name).value  # noqa: E731

        self.mode = g("mode")
        if self.mode not in ("lockstep", "realtime"):
            raise ParamError(f"mode: expected 'lockstep' or 'realtime', got {self.mode!r}")
        params = robot.with_overrides(simulation={
            "physics_dt": g("physics_dt"), "control_rate": g("control_rate"), "tactile_rate": g("tactile_rate"),
            "max_qacc": g("max_qacc")})
        seed = g("cave_seed") if g("world") == "cave" else g("terrain_seed")
        self.world = make_world(g("world"), g("terrain"), seed)
        self.sim = CobraSim(self.world, params)
        sx, sy = g("start_x"), g("start_y")
        default = self.world.default_start()
        self.start = (default[0] if math.isnan(sx) else sx, default[1] if math.isnan(sy) else sy, g("start_yaw"))
        self.sim.reset(*self.start)
        self.tick_ns = int(round(self.sim.control_dt * 1e9))
        self.n = self.sim.n_joints
        self.links = self.sim.layout.link.astype(np.uint16)

        self.pub_clock = self.create_publisher(Clock, Topic.CLOCK, TICK_QOS)
        self.pub_joints = self.create_publisher(JointState, Topic.JOINT_STATES, TICK_QOS)
        self.pub_imu = self.create_publisher(Imu, Topic.IMU, TICK_QOS)
        self.pub_odom = self.create_publisher(Odometry, Topic.ODOM, TICK_QOS)
        self.pub_tactile = self.create_publisher(PointCloud2, Topic.TACTILE, TICK_QOS)
        self.pub_map = self.create_publisher(OccupancyGrid, Topic.MAP, LATCHED_QOS)
        self.health = Health(self)
        self.create_subscription(JointState, Topic.JOINT_COMMANDS, self.health.guard(Topic.JOINT_COMMANDS, self.on_command),
                                 TICK_QOS)

        self.bad_commands = 0
        self.republished = 0             # lockstep: ticks after t = 0 published again (nobody answered)
        self.sent = []                   # lockstep: what the last two ticks published, to re-publish
        self.last_odom = None            # the newest /odom published
        self.waiting_since = time.monotonic()
        self.published_at = {}           # stamp -> wall time /joint_states went out
        # sim-to-effort latency of the last LATENCY_WINDOW answered ticks, in a preallocated ring
        # (a list of every tick grew by 4 MB over a 30 sim-minute soak, tests/reliability/test_soak.py)
        self.latencies_ms = np.zeros(LATENCY_WINDOW, np.float32)
        self.latency_count = 0
        self.late_ticks = 0              # realtime: ticks that ran more than a period late
        self.last_tick_wall = None
        self.stepper = SimStepper(self.sim, self.mode, g("odom_rate"), JointPID(self.n, load_gains(self.n)))
        self.pub_map.publish(ros_io.occupancy_msg(0, self.world.traversability_grid()))
        self.viewer, self.viewer_synced = None, 0.0
        if g("viewer"):
            self.open_viewer()
        self.get_logger().info(
            f"{self.world.name} ({self.world.description}), start {self.start}, mode {self.mode}, "
            f"tick {self.sim.control_dt * 1e3:.1f} ms, /tactile every {self.stepper.tactile_every} ticks")
        self.stall = self.health.stall_clock("a tick's /joint_commands")
        if self.mode == "lockstep":
            self.warned_at = 0.0
            self.publish_state()
            self.create_timer(0.2, self.watchdog)
        else:
            self.rtf = g("real_time_factor")
            self.create_timer(self.sim.control_dt / self.rtf, self.realtime_tick)

    # ----------------------------------------------------------------- sim -> ROS
    @property
    def now_ns(self) -> int:
        return self.stepper.now_ns

    def publish_state(self, republish: bool = False) -> None:
        """Publish tick t. ``republish`` (lockstep, nobody answered): the tick before and this
        one again, as they were sent (/clock of this one only: time never runs back). The
        tick before too, because /local_nav, off the tick's critical path, may have lost it
        while /joint_ctrl answered it; every node answers a tick that comes again with what it
        sent the first time."""
        if republish:
            for k, sent in enumerate(self.sent):
                for pub, msg in sent:
                    if pub is not self.pub_clock or k == len(self.sent) - 1:
                        pub.publish(msg)
            if self.last_odom is not None and not any(pub is self.pub_odom for sent in self.sent for pub, _ in sent):
                self.pub_odom.publish(self.last_odom)   # the newest /odom, for a /local_nav started again
            return
        tick, sim = self.stepper.tick(), self.sim
        ns = tick.ns
        # /joint_states first: it is what the controllers answer, so it starts the tick's
        # critical path; the rest of the tick's messages follow while they compute.
        sent = [(self.pub_joints, ros_io.joint_state_msg(ns, sim.joint_positions(), sim.joint_velocities(),
                                                         sim.joint_efforts()))]
        self.pub_joints.publish(sent[0][1])
        self.waiting_since = time.monotonic()
        self.published_at[ns] = self.waiting_since
        if len(self.published_at) > 200:
            del self.published_at[min(self.published_at)]
        sent.append((self.pub_clock, ros_io.clock_msg(ns)))
        if tick.odom:
            pos, yaw = sim.robot_pose()
            lin, rate = sim.robot_velocity()
            self.last_odom = ros_io.odom_msg(ns, pos, yaw, lin, rate)
            sent.append((self.pub_odom, self.last_odom))
        sent.append((self.pub_imu, ros_io.imu_msg(ns, sim.imu())))
        if tick.tactile:
            sent.append((self.pub_tactile, ros_io.tactile_msg(ns, sim.taxel_positions(), sim.tactile(), self.links)))
        for pub, msg in sent[1:]:
            pub.publish(msg)
        if self.mode == "lockstep":
            self.sent = self.sent[-1:] + [sent]

    def open_viewer(self) -> None:
        import os
        if not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
            self.get_logger().warn("viewer: no display (DISPLAY is not set); running without it")
            return
        try:
            import mujoco.viewer
            self.viewer = mujoco.viewer.launch_passive(self.sim.model, self.sim.data)
        except Exception as exc:        # no GL, no GLFW: the sim runs on without a window
            self.get_logger().warn(f"viewer: could not open MuJoCo's viewer ({exc}); running without it")

    def step(self) -> None:
        """Step the sim if its schedule says so (SimStepper.update), report a divergence or a
        hold, and publish the next tick."""
        t = self.stepper.update()
        if t is None:
            return
        if t.diverged is not None:
            self.get_logger().error(t.diverged)
            self.health.counters["divergences"] = self.sim.divergences
            self.health.set(WARN, f"simulation diverged {self.sim.divergences} time(s); the last at "
                                  f"t={(t.ns - self.tick_ns) / 1e9:.2f} s, put back in its last safe state")
        if t.hold == "stale":
            self.health.set(WARN, "no /joint_commands in the last 50 ms of sim time: holding position")
        elif t.hold == "fresh":
            self.health.set(OK, "commands fresh again")
        if self.viewer is not None and time.monotonic() - self.viewer_synced > 1 / 30:
            if self.viewer.is_running():
                self.viewer.sync()
            self.viewer_synced = time.monotonic()
        self.publish_state()

    # ----------------------------------------------------------------- ROS -> sim
    def parse_command(self, msg: JointState) -> np.ndarray:
        """The efforts in joint order (NaN: no torque), or BadMessage (counted in bad_commands)."""
        topic = "/joint_commands"
        try:
            order = joint_order(topic, msg.name, ros_io.JOINT_NAMES)
            effort = joint_array(topic, "effort", msg.effort, order, self.n, allow_nan=True)
        except BadMessage:
            self.bad_commands += 1
            raise
        return np.where(np.isnan(effort), 0.0, effort)

    def on_command(self, msg: JointState) -> None:
        ns = stamp_ns(msg.header.stamp)
        if self.mode == "lockstep":
            if ns != self.now_ns:
                return            # an answer to an earlier tick (or a stray publisher)
            effort = self.parse_command(msg)   # a bad one is dropped: tick t waits on for a good one
            sent = self.published_at.pop(ns, None)
            if sent is not None:
                self.record_latency(sent)
            if self.stall.since is not None:  # the tick had waited: the stall (if it was one) is over
                self.stall.done(time.monotonic())
                self.health.report_stall(self.stall, time.monotonic())
            self.stepper.put(ns, effort)
            self.step()
        else:
            if ns > self.now_ns:
                self.bad_commands += 1
                raise BadMessage("/joint_commands", "header.stamp", f"t={ns / 1e9:.3f} s is ahead of the "
                                 f"sim's t={self.now_ns / 1e9:.3f} s")
            effort = self.parse_command(msg)
            sent = self.published_at.pop(ns, None)
            if sent is not None:
                self.record_latency(sent)
            self.stepper.put(ns, effort)       # the newest is held (SimStepper)

    def watchdog(self) -> None:
        """Lockstep: re-publish tick t while nobody answers it (a subscriber that joined late
        missed it, or an answer was lost: every node answers a tick that comes again with what
        it sent the first time), and report the wait on /diagnostics: WARN (stalled) after
        lockstep_warn_after, ERROR after lockstep_error_after, naming the stamp it waits for."""
        now = time.monotonic()
        waited = now - self.waiting_since
        if waited < 0.2:
            return
        self.publish_state(republish=True)
        if self.stepper.ticks > 0:            # (t = 0 waits for a goal: not a lost message)
            self.republished += 1
            self.health.counters["republished_ticks"] = self.republished
        self.stall.wait(f"/joint_commands stamped t={self.now_ns / 1e9:.2f} s", self.waiting_since)
        self.health.report_stall(self.stall, now)
        if waited > self.stall.warn_after and now - self.warned_at > 10:
            self.warned_at = now
            self.get_logger().warn(f"lockstep: waiting {waited:.0f} s for /joint_commands stamped "
                                   f"t={self.now_ns / 1e9:.2f} s (are /joint_ctrl and /local_nav up, "
                                   "and has a goal been sent?)")

    def realtime_tick(self) -> None:
        sim, now = self.sim, time.monotonic()
        period = sim.control_dt / self.rtf
        if self.last_tick_wall is not None and now - self.last_tick_wall > 2 * period:
            self.late_ticks += 1                 # this tick came a whole period late
        self.last_tick_wall = now
        self.step()

def main():
    run(SimNode, "cobra_sim", (ParamError, ValueError))


if __name__ == "__main__":
    main()
