"""A node's health: guarded callbacks, throttled drop warnings and its /diagnostics status.

The ROS side (rclpy, diagnostic_msgs), like spin_ros.py: only the ``*_node.py`` wrappers and
run_stack's observer use it; the ROS-free core (msg_checks.py, pid.py, tick_sync.py) never does.

Every node of the stack builds one ``Health``. It

- wraps each subscription callback (``guard``): a ``BadMessage`` (cobra_common.msg_checks)
  is dropped with a warning that names the topic and the field, throttled per (topic, field);
  any other exception is logged as an error, throttled, and counted, and never leaves the
  callback (a node never dies of a message);
- holds the node's state (``set``: OK, WARN or ERROR with a message, as ros2_control's
  controllers and diagnostic_updater report), logged when it changes;
- publishes it on /diagnostics (diagnostic_msgs/DiagnosticArray, the ROS-standard topic that
  rqt_robot_monitor and diagnostic_aggregator read) when it changes and once a second of wall
  time, with the drop and error counts as values.

The watchdog timers that the nodes build with ``wall_timer`` run on the steady clock, not on
/clock: a stopped simulation stops /clock, and a watchdog must still fire then.
"""

from __future__ import annotations

import collections
import time
import traceback

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.clock import Clock, ClockType

from cobra_common.contract import Topic
from cobra_common.msg_checks import BadMessage
from cobra_common.tick_sync import StallClock

OK, WARN, ERROR = DiagnosticStatus.OK, DiagnosticStatus.WARN, DiagnosticStatus.ERROR
LEVEL_NAMES = {OK: "OK", WARN: "WARN", ERROR: "ERROR"}
THROTTLE_S = 5.0


class Health:
    def __init__(self, node, hardware_id: str = "cobra"):
        self.node, self.hardware_id = node, hardware_id
        self.log = node.get_logger()
        self.dropped: collections.Counter = collections.Counter()      # topic -> messages dropped
        self.errors: collections.Counter = collections.Counter()       # topic -> callback exceptions
        self.counters: collections.Counter = collections.Counter()     # node-specific (divergences, ...)
        self.level, self.message = OK, "ok"
        self._said: dict = {}                                          # throttle key -> monotonic time
        self.pub = node.create_publisher(DiagnosticArray, Topic.DIAGNOSTICS, 10)
        self.wall_timer(1.0, self.publish)

    def wall_timer(self, period_s: float, callback):
        """A timer on the steady clock (fires while /clock stands still)."""
        return self.node.create_timer(period_s, callback, clock=Clock(clock_type=ClockType.STEADY_TIME))

    # ---------------------------------------------------------------- messages
    def guard(self, topic: str, callback):
        """``callback`` wrapped so that nothing raises out of it."""
        def guarded(msg):
            try:
                callback(msg)
            except BadMessage as exc:
                self.drop(exc)
            except Exception as exc:         # noqa: BLE001  a node never dies of a message
                if not self.node.context.ok():
                    return                       # shutting down: publishing (and logging to /rosout) fails
                self.errors[topic] += 1
                if self._due(("error", topic)):
                    where = traceback.extract_tb(exc.__traceback__)[-1]
                    try:
                        self.log.error(f"{topic}: callback failed ({type(exc).__name__}: {exc}, at "
                                       f"{where.filename.rsplit('/', 1)[-1]}:{where.lineno}); message dropped, "
                                       f"{self.errors[topic]} so far")
                    except Exception:            # noqa: BLE001  (the context went down meanwhile)
                        pass
        return guarded

    def drop(self, exc: BadMessage) -> None:
        self.dropped[exc.topic] += 1
        if self._due(("drop", exc.topic, exc.field)):
            self.log.warn(f"{exc} ({self.dropped[exc.topic]} dropped on {exc.topic} so far)")

    def _due(self, key) -> bool:
        now = time.monotonic()
        if now - self._said.get(key, -1e9) < THROTTLE_S:
            return False
        self._said[key] = now
        return True

    # ---------------------------------------------------------------- state
    def set(self, level: int, message: str) -> bool:
        """Change the node's state; True (and logged, and published) if it changed."""
        if (level, message) == (self.level, self.message):
            return False
        self.level, self.message = level, message
        text = f"status {LEVEL_NAMES[level]}: {message}"
        # (one call site per severity: rclpy refuses a call site whose severity changes)
        if level == ERROR:
            self.log.error(text)
        elif level == WARN:
            self.log.warn(text)
        else:
            self.log.info(text)
        self.publish()
        return True

    def stall_clock(self, waits_for: str) -> StallClock:
        """The node's lockstep wait (cobra_common.tick_sync.StallClock), with its two
        thresholds declared as parameters (changeable at run time; read by ``report_stall``)."""
        from rcl_interfaces.msg import FloatingPointRange, ParameterDescriptor
        for name, default, top, what in (
                ("lockstep_warn_after", 2.0, 600.0, f"WARN (stalled) after waiting this long for {waits_for}"),
                ("lockstep_error_after", 30.0, 3600.0, "ERROR after waiting this long")):
            self.node.declare_parameter(name, default, ParameterDescriptor(
                description=f"lockstep: {what} (wall s)",
                floating_point_range=[FloatingPointRange(from_value=0.1, to_value=top, step=0.0)]))
        return StallClock()

    def report_stall(self, stall: StallClock, now: float) -> None:
        """A lockstep node's wait on /diagnostics: its counters, WARN then ERROR while it is
        stalled, naming what it waits for, and OK again ("running") once the stall is over."""
        stall.warn_after = self.node.get_parameter("lockstep_warn_after").value
        stall.error_after = self.node.get_parameter("lockstep_error_after").value
        self.counters.update(stall.counters(now))
        state = stall.status(now)
        if state is not None:
            self.set((OK, WARN, ERROR)[state[0]], state[1])
        elif self.message.startswith("stalled"):
            self.set(OK, "running")

    def status(self) -> DiagnosticStatus:
        values = {"dropped_messages": sum(self.dropped.values()), "callback_errors": sum(self.errors.values())}
        values.update({f"dropped {t}": n for t, n in sorted(self.dropped.items())})
        values.update(sorted(self.counters.items()))
        return DiagnosticStatus(level=self.level, name=self.node.get_name(), message=self.message,
                                hardware_id=self.hardware_id,
                                values=[KeyValue(key=k, value=str(v)) for k, v in values.items()])

    def publish(self) -> None:
        out = DiagnosticArray(status=[self.status()])
        out.header.stamp = self.node.get_clock().now().to_msg()
        self.pub.publish(out)
