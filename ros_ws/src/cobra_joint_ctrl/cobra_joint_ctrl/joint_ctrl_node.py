"""/joint_ctrl: the PID joint loop (cobra_joint_ctrl.pid) between /joint_targets and the sim,
around its ROS-free core (cobra_joint_ctrl.joint_ctrl.JointCtrl: the pairing and the hold).

For every /joint_states tick t it publishes /joint_commands (efforts, N·m) stamped t.
- lockstep: it answers tick t once the targets it pairs with are in: with
  ``target_delay_ticks`` = 1 (the default) those of the tick before, /joint_targets(t - 1),
  so the tick's critical path is sim -> joint_ctrl -> sim while /local_nav computes the next
  targets alongside (a one-tick, 10 ms, pipeline delay, the same in every run); with 0 it
  waits for /joint_targets(t);
- realtime: it uses the newest targets it has.
Watchdog (ros2_control's behaviour on timeout, README "Failure behaviour"):
- realtime: targets older than ``command_timeout`` (sim s) are stale: the joints hold the
  posture they had when the targets went stale (status WARN) until fresh targets come;
- either mode: no /joint_states for ``state_timeout`` (wall s; the lockstep sim republishes a
  waiting tick every 0.2 s, so a waiting stack is not a silent one) means the sensors are gone:
  it reports ERROR and (realtime; a lockstep sim steps only on an answer) commands zero effort
  at 10 Hz, and goes back to OK by itself when they return;
- lockstep, lost messages: a /joint_states tick that comes again (the sim re-publishes a tick
  nobody answered) is answered again with the /joint_commands sent the first time (a run is
  the same whether or not messages were lost); targets that do not come are waited for, and
  a wait past ``lockstep_warn_after`` is WARN (stalled), past ``lockstep_error_after`` ERROR.
The state is on /diagnostics (cobra_common.health_ros). Messages are validated
(cobra_common.msg_checks): joints are taken by name, and a non-finite or wrong-size field
or a stamp that goes back or lies ahead of the clock drops the message with a throttled
warning. Gains are parameters, validated, and can change at run time.
"""

from __future__ import annotations

import time

import numpy as np
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor, SetParametersResult
from rclpy.node import Node
from sensor_msgs.msg import JointState

from cobra_common.contract import JOINT_NAMES, N_JOINTS, Topic
from cobra_common.health_ros import ERROR, OK, WARN, Health
from cobra_common.joint_msgs import joint_answer
from cobra_common.msg_checks import StampGate, joint_array, joint_order
from cobra_common.spin_ros import TICK_QOS, run
from cobra_common.tick_sync import AnswerCache, stamp_ns
from cobra_joint_ctrl.joint_ctrl import JointCtrl
from cobra_joint_ctrl.pid import GAIN_RANGES, JointPID, check_gain, load_gains

N = N_JOINTS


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
        self.declare_parameter("state_timeout", 1.0, ParameterDescriptor(
            description="wall seconds without /joint_states after which it commands zero effort (ERROR)",
            floating_point_range=[FloatingPointRange(from_value=0.3, to_value=60.0, step=0.0)]))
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
        self.core = JointCtrl(self.pid, self.lockstep, self.get_parameter("target_delay_ticks").value,
                              self.get_parameter("command_timeout").value)
        self.answers = AnswerCache()             # lockstep: what each recent tick was answered with
        self.first_seen: dict[int, float] = {}   # lockstep: stamp -> when its /joint_states came first
                                                 # (when its wait began)
        self.states_wall = None                  # monotonic time of the last /joint_states
        # (lockstep: the sim re-publishes the tick before the current one after it, and /local_nav
        # its last two answers: a stamp one tick back is no replay)
        self.stamps = StampGate(backwards_tolerance_ns=100_000_000 if self.lockstep else 0)
        self.health = Health(self)
        self.stall = self.health.stall_clock("a tick's /joint_targets")
        self.pub = self.create_publisher(JointState, Topic.JOINT_COMMANDS, TICK_QOS)
        self.create_subscription(JointState, Topic.JOINT_STATES, self.health.guard(Topic.JOINT_STATES, self.on_states),
                                 TICK_QOS)
        self.create_subscription(JointState, Topic.JOINT_TARGETS, self.health.guard(Topic.JOINT_TARGETS, self.on_targets),
                                 TICK_QOS)
        self.health.wall_timer(0.1, self.watchdog)
        self.health.set(WARN, "waiting for /joint_states")

    # ---------------------------------------------------------------- parameters
    def set_gains_from_parameters(self) -> None:
        self.pid.set_gains(**{k: self.get_parameter(k).value for k in GAIN_RANGES})

    def on_set_parameters(self, params) -> SetParametersResult:
        try:
            gains = {p.name: check_gain(p.name, p.value, N) for p in params if p.name in GAIN_RANGES}
        except (ValueError, TypeError) as exc:
            return SetParametersResult(successful=False, reason=str(exc))
        self.pid.set_gains(**gains)
        for p in params:
            if p.name == "command_timeout":
                self.core.command_timeout = float(p.value)
        return SetParametersResult(successful=True)

    # ---------------------------------------------------------------- messages
    def clock_ns(self) -> int:
        return self.get_clock().now().nanoseconds

    def on_targets(self, msg: JointState) -> None:
        topic = "/joint_targets"
        order = joint_order(topic, msg.name, JOINT_NAMES)
        position = joint_array(topic, "position", msg.position, order, N)
        velocity = joint_array(topic, "velocity", msg.velocity, order, N, required=False)
        ns = self.stamps.check(topic, stamp_ns(msg.header.stamp), self.clock_ns())
        self.core.put("targets", ns, (position, velocity))
        self.answer()                         # a tick that was waiting for these targets

    def on_states(self, msg: JointState) -> None:
        topic = "/joint_states"
        order = joint_order(topic, msg.name, JOINT_NAMES)
        q = joint_array(topic, "position", msg.position, order, N)
        # A NaN velocity means "no data": the PID drops that joint's derivative term.
        qd = joint_array(topic, "velocity", msg.velocity, order, N, allow_nan=True)
        # (the sim's /clock of t follows its /joint_states of t: within the 1 s that the gate allows)
        ns = self.stamps.check(topic, stamp_ns(msg.header.stamp), self.clock_ns())
        self.states_wall = time.monotonic()
        if self.health.level == ERROR:
            self.health.set(OK, "/joint_states back")
        elif self.health.message == "waiting for /joint_states":
            self.health.set(OK, "running")
        if self.core.comes_again(ns):         # the tick came again: its answer was lost
            again = self.answers.get(ns)
            if again is not None:
                self.pub.publish(again)
            return
        self.core.put("states", ns, (q, qd))
        self.answer()

    def watchdog(self) -> None:
        """No /joint_states for state_timeout: zero effort, ERROR; a lockstep tick waiting for
        its targets: stalled (see the module docstring)."""
        if self.stall.since is not None:
            self.health.report_stall(self.stall, time.monotonic())
        if self.states_wall is None:
            return
        timeout = self.get_parameter("state_timeout").value
        if time.monotonic() - self.states_wall < timeout:
            return
        if self.lockstep:
            # The lockstep sim steps only on an answer to its tick: nothing to command. (A zero
            # effort stamped with the last tick answered would be taken for that tick's answer
            # when the first one was lost, and the run would depend on the loss.)
            self.health.set(ERROR, f"no /joint_states for over {timeout:g} s")
            return
        self.health.set(ERROR, f"no /joint_states for over {timeout:g} s: commanding zero effort")
        self.pid.reset()                         # no integral wound up while blind
        out = JointState()
        out.header.stamp = self.get_clock().now().to_msg()
        out.name = JOINT_NAMES
        out.effort = [0.0] * N
        self.pub.publish(out)

    def answer(self) -> None:
        """Publish every tick the core answers (JointCtrl.update), and report a wait or a hold."""
        answers, wait = self.core.update()
        now = time.monotonic()
        for a in answers:
            if a.hold == "stale":
                self.health.set(WARN, "/joint_targets stale: holding the measured posture")
            elif a.hold == "fresh":
                self.health.set(OK, "/joint_targets fresh again")
            out = joint_answer(a.ns, "effort", a.effort)
            self.pub.publish(out)
            if self.lockstep:
                self.answers.put(a.ns, out)
                if self.first_seen:
                    self.first_seen = {k: v for k, v in self.first_seen.items() if k > a.ns}
                if self.stall.since is not None:
                    self.stall.done(now)
                    self.health.report_stall(self.stall, now)
        if wait is not None:
            # Wait for the targets stamped key. When they were lost on the way, the sim
            # re-publishes this tick and the one before, and /local_nav sends them again (or,
            # started again after a crash, answers the tick before for the first time).
            self.stall.wait(wait.what, self.first_seen.setdefault(wait.tick, now))


def main():
    run(JointCtrlNode, "joint_ctrl", (ValueError,))


if __name__ == "__main__":
    main()
