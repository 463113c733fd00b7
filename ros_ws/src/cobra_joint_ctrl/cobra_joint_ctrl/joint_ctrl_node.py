"""/joint_ctrl: the PID joint loop (cobra_joint_ctrl.pid) between /joint_targets and the sim.

For every /joint_states tick t it publishes /joint_commands (efforts, N·m) stamped t.
- lockstep: it answers tick t once the targets it pairs with are in: with
  ``target_delay_ticks`` = 1 (the default) those of the tick before, /joint_targets(t - 1),
  so the tick's critical path is sim -> joint_ctrl -> sim while /local_nav computes the next
  targets alongside (a one-tick, 10 ms, pipeline delay, the same in every run); with 0 it
  waits for /joint_targets(t);
- realtime: it uses the newest targets it has.
``command_timeout`` (sim s): when the targets are older than that, the joints hold the posture
they had when the targets went stale, and the node says so once. Non-finite or wrong-size
targets are dropped with a throttled warning. Gains are parameters, validated, and can change
at run time.
"""

from __future__ import annotations

import numpy as np
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor, SetParametersResult
from rclpy.node import Node
from sensor_msgs.msg import JointState

from cobra_joint_ctrl.spin_ros import JOINT_NAMES, TICK_QOS, run
from cobra_joint_ctrl.pid import GAIN_RANGES, JointPID, check_gain, load_gains
from cobra_joint_ctrl.tick_sync import StampBuffer, split_ns, stamp_ns

N = 11


class JointCtrlNode(Node):
    def __init__(self):
        super().__init__("joint_ctrl")
        defaults = load_gains(N)
        for name, (lo, hi) in GAIN_RANGES.items():
            # One number for every joint, or a list of 11 (joint_1..joint_11); validated in
            # on_set_parameters, since a descriptor's range cannot cover both types.
            v = getattr(defaults, name)
            default = float(v[0]) if np.all(v == v[0]) else [float(x) for x in v]
            self.declare_parameter(name, default, ParameterDescriptor(
                description=f"PID {name}: a number or 11 numbers in [{lo}, {hi}]", dynamic_typing=True))
        self.declare_parameter("command_timeout", 0.2, ParameterDescriptor(
            description="sim seconds after which targets are stale and the posture is held",
            floating_point_range=[FloatingPointRange(from_value=0.01, to_value=10.0, step=0.0)]))
        self.declare_parameter("lockstep", True, ParameterDescriptor(
            description="answer each tick only with the targets it pairs with (see target_delay_ticks)",
            read_only=True))
        self.declare_parameter("target_delay_ticks", 1, ParameterDescriptor(
            description="lockstep: pair /joint_states(t) with /joint_targets of this many ticks before "
                        "(1 takes /local_nav off the tick's critical path; 0 waits for targets(t))",
            read_only=True, integer_range=[IntegerRange(from_value=0, to_value=1, step=1)]))
        self.pid = JointPID(N, defaults)
        self.set_gains_from_parameters()
        self.add_on_set_parameters_callback(self.on_set_parameters)
        self.lockstep = self.get_parameter("lockstep").value
        self.delay = self.get_parameter("target_delay_ticks").value
        self.buffer = StampBuffer(["states", "targets"])
        self.last_tick = -1
        self.targets_ns = None
        self.targets = None
        self.holding = False
        self.pub = self.create_publisher(JointState, "/joint_commands", TICK_QOS)
        self.create_subscription(JointState, "/joint_states", self.on_states, TICK_QOS)
        self.create_subscription(JointState, "/joint_targets", self.on_targets, TICK_QOS)

    # ---------------------------------------------------------------- parameters
    def set_gains_from_parameters(self) -> None:
        self.pid.set_gains(**{k: self.get_parameter(k).value for k in GAIN_RANGES})

    def on_set_parameters(self, params) -> SetParametersResult:
        try:
            gains = {p.name: check_gain(p.name, p.value, N) for p in params if p.name in GAIN_RANGES}
        except (ValueError, TypeError) as exc:
            return SetParametersResult(successful=False, reason=str(exc))
        self.pid.set_gains(**gains)
        return SetParametersResult(successful=True)

    # ---------------------------------------------------------------- messages
    def on_targets(self, msg: JointState) -> None:
        position = np.asarray(msg.position, dtype=float)
        if position.shape != (N,) or (msg.name and list(msg.name) != JOINT_NAMES):
            self.get_logger().warn(f"/joint_targets: expected {N} positions for joint_1..joint_11, got "
                                   f"{position.size}; dropped", throttle_duration_sec=5.0)
            return
        if not np.all(np.isfinite(position)):
            self.get_logger().warn("/joint_targets: non-finite positions; dropped", throttle_duration_sec=5.0)
            return
        ns = stamp_ns(msg.header.stamp)
        velocity = np.asarray(msg.velocity, dtype=float) if len(msg.velocity) == N else None
        self.buffer.put("targets", ns, (position, velocity))
        if self.targets_ns is None or ns >= self.targets_ns:
            self.targets_ns, self.targets = ns, (position, velocity)
        for pending in sorted(k for k in self.buffer.store["states"] if k > self.last_tick):
            self.try_answer(pending)          # a tick that was waiting for these targets

    def on_states(self, msg: JointState) -> None:
        q = np.asarray(msg.position, dtype=float)
        qd = np.asarray(msg.velocity, dtype=float)
        if q.shape != (N,) or qd.shape != (N,):
            self.get_logger().warn("/joint_states: expected 11 positions and velocities; dropped",
                                   throttle_duration_sec=5.0)
            return
        ns = stamp_ns(msg.header.stamp)
        self.buffer.put("states", ns, (q, qd))
        self.try_answer(ns)

    def try_answer(self, ns: int) -> None:
        if ns <= self.last_tick or self.buffer.get("states", ns) is None:
            return
        q, qd = self.buffer.get("states", ns)
        if self.lockstep:
            # The first tick has no tick before it: it waits for its own targets, which also
            # holds the whole stack at t = 0 until /local_nav has a waypoint.
            key = ns if (self.delay == 0 or self.last_tick < 0) else self.last_tick
            paired = self.buffer.get("targets", key)
            if paired is None:
                return                           # wait for /joint_targets stamped key
            target, target_velocity = paired
        else:
            target, target_velocity = self.current_targets(ns, q)
        dt = (ns - self.last_tick) / 1e9 if self.last_tick >= 0 else 0.0
        if dt <= 0.0:
            dt = 0.01
        effort = self.pid.update(target, q, qd, dt, target_velocity)
        self.last_tick = ns
        self.buffer.drop_before(ns if self.delay == 0 else self.last_tick)
        out = JointState()
        out.header.stamp.sec, out.header.stamp.nanosec = split_ns(ns)
        out.name = JOINT_NAMES
        out.effort = [float(v) for v in effort]
        self.pub.publish(out)

    def current_targets(self, ns: int, q: np.ndarray):
        timeout_ns = self.get_parameter("command_timeout").value * 1e9
        if self.targets is not None and ns - self.targets_ns <= timeout_ns:
            if self.holding:
                self.get_logger().info("/joint_targets fresh again")
                self.holding = False
            return self.targets
        if not self.holding:
            self.holding = True
            self.hold_posture = q.copy()
            self.get_logger().warn("/joint_targets stale: holding the measured posture")
        return self.hold_posture, None


def main():
    run(JointCtrlNode, "joint_ctrl", (ValueError,))


if __name__ == "__main__":
    main()
