"""What every node shares: the contract's QoS, and main(): init, build the
node, spin it, shut down cleanly.

The executor. In rclpy the executor, not DDS, is the cost of a message: the
SingleThreadedExecutor rebuilds its wait set in Python on every wake-up, so each callback
pays for every entity of the node (a parameter service, a publisher's QoS-event handlers).
Measured here: 60 us per callback for a bare node, 200 us for a node shaped like /cobra_sim
(7 parameter services, 6 publishers, 3 subscriptions). The EventsExecutor
(rclpy.experimental, C++) dispatches each event as it comes, at a flat cost, and lifts the
lockstep stack from about 4x to about 7x real time (``scripts/bench.py stack`` measures both
side by side). It is the default. In this rclpy build (7.1.6) its ``spin()`` busy-waits and
never fires timers, while ``spin_once(timeout)`` works; so the loop below drives it with
``spin_once``, which also lets SIGINT/SIGTERM end the loop. ``COBRA_EXECUTOR=single`` selects
the SingleThreadedExecutor. A ``spin_once`` that has not come back for ``HANG_DUMP_S`` prints
every thread's traceback to stderr (the node's log; faulthandler, which needs no GIL): once in
a while under a flood /local_nav has gone silent with no log line, and the dump says where
(docs/failure_behaviour.md).

A node that cannot start (a bad parameter, or a parameter name it does not declare, from a
params file or a ``-p`` override: a typo would otherwise be ignored) prints why and exits
with status 2; Ctrl-C and SIGTERM end it with status 0.
"""

from __future__ import annotations

import faulthandler
import math
import os
import sys
import threading
import time

import rclpy
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

# The QoS of the contract's topics (its names and counts: cobra_common.contract).
# Tick topics: reliable (a lost message would stall lockstep), keep the last 10, volatile.
TICK_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=10, reliability=ReliabilityPolicy.RELIABLE)
# /waypoint: as TICK_QOS, but kept for a late-joining subscriber. The planner answers the /odom
# of t = 0 once, before the lockstep can move on; a /local_nav whose subscription matched a
# moment later would miss it, and the stack would wait at t = 0 for ever (seen once a node's
# start-up got slower).
WAYPOINT_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=10, reliability=ReliabilityPolicy.RELIABLE,
                          durability=DurabilityPolicy.TRANSIENT_LOCAL)
# /map and /plan: latched for late joiners.
LATCHED_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1, reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.TRANSIENT_LOCAL)
EXECUTORS = ("events", "single")
TEARDOWN_S = 5.0
HANG_DUMP_S = 30.0       # wall s a spin_once may take before every thread's traceback is dumped


def executor_kind() -> str:
    kind = os.environ.get("COBRA_EXECUTOR", "events")
    if kind not in EXECUTORS:
        raise ValueError(f"COBRA_EXECUTOR: expected one of {EXECUTORS}, got {kind!r}")
    return kind


def make_executor(kind: str, context=None):
    if kind == "events":
        from rclpy.experimental import EventsExecutor
        return EventsExecutor(context=context)
    return SingleThreadedExecutor(context=context)


def spin(executor, kind: str, hang_dump_s: float | None = None, ok=None) -> None:
    """Spin ``executor`` until the context ends (``ok``, default rclpy.ok); a spin_once that has
    not come back in ``hang_dump_s`` (default HANG_DUMP_S) dumps every thread's traceback to stderr."""
    if kind == "single":
        executor.spin()
        return
    ok = ok or rclpy.ok
    hang_dump_s = HANG_DUMP_S if hang_dump_s is None else hang_dump_s
    armed = -math.inf
    try:
        while ok():                        # see the module docstring: spin_once, not spin
            now = time.monotonic()
            if now - armed > min(1.0, hang_dump_s / 2):     # re-armed about once a second
                faulthandler.dump_traceback_later(hang_dump_s, exit=False)
                armed = now
            try:
                executor.spin_once(timeout_sec=0.1)
            except RuntimeError:
                # SIGINT/SIGTERM shut the context down under a spin_once in flight: it then fails
                # to hand its event to Python. Anything else is a real error.
                if ok():
                    raise
    finally:
        faulthandler.cancel_dump_traceback_later()


def run(factory, name: str, startup_errors: tuple = (ValueError,)) -> None:
    try:
        kind = executor_kind()
    except ValueError as exc:
        print(f"{name}: {exc}", file=sys.stderr, flush=True)
        raise SystemExit(2) from None
    rclpy.init(args=sys.argv)
    try:
        node = factory()
        check_overrides(node)
    except startup_errors as exc:
        print(f"{name}: {exc}", file=sys.stderr, flush=True)
        rclpy.try_shutdown()
        raise SystemExit(2) from None
    executor = make_executor(kind)
    executor.add_node(node)
    try:
        spin(executor, kind)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        # Teardown of the EventsExecutor (rclpy 7.1.6) has been seen to hang once in many
        # runs after the node was destroyed; a node asked to stop must stop, so a watchdog
        # ends the process if the teardown takes longer than TEARDOWN_S.
        watchdog = threading.Timer(TEARDOWN_S, _exit_now, args=(name,))
        watchdog.daemon = True
        watchdog.start()
        executor.shutdown()
        node.destroy_node()
        rclpy.try_shutdown()
        watchdog.cancel()


def check_overrides(node) -> None:
    """ValueError naming every parameter given to ``node`` (params file, -p) that it does not declare."""
    unknown = sorted(set(node._parameter_overrides) - set(node._parameters))
    if unknown:
        known = sorted(n for n in node._parameters if n not in ("use_sim_time", "start_type_description_service"))
        node.destroy_node()
        raise ValueError(f"unknown parameter(s) {', '.join(unknown)} (in a params file or a -p override); "
                         f"this node declares {', '.join(known)}")


def _exit_now(name: str) -> None:
    print(f"{name}: teardown took longer than {TEARDOWN_S} s; exiting", file=sys.stderr, flush=True)
    sys.stdout.flush()
    os._exit(0)
