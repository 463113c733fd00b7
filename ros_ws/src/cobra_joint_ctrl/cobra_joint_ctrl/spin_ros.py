"""What every node shares: the contract's joint names and QoS, and main(): init, build the
node, spin it, shut down cleanly.

The executor is rclpy's SingleThreadedExecutor. (rclpy.experimental's EventsExecutor would be
cheaper per callback, but in this rclpy build its timers never fire and its shutdown hangs, so
COBRA_EXECUTOR=events is there only to measure it.) A node that cannot start (a bad parameter) prints why and exits with status 2; Ctrl-C and
SIGTERM end it with status 0.
"""

from __future__ import annotations

import os
import sys

import rclpy
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

# The interface contract every node and tool shares (README, "The ROS 2 stack").
JOINT_NAMES = [f"joint_{i}" for i in range(1, 12)]
# Tick topics: reliable (a lost message would stall lockstep), keep the last 10, volatile.
TICK_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=10, reliability=ReliabilityPolicy.RELIABLE)
# /map and /plan: latched for late joiners.
LATCHED_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1, reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.TRANSIENT_LOCAL)


def make_executor():
    if os.environ.get("COBRA_EXECUTOR", "single") == "events":
        from rclpy.experimental import EventsExecutor
        return EventsExecutor()
    return SingleThreadedExecutor()


def run(factory, name: str, startup_errors: tuple = (ValueError,)) -> None:
    rclpy.init(args=sys.argv)
    try:
        node = factory()
    except startup_errors as exc:
        print(f"{name}: {exc}", file=sys.stderr, flush=True)
        rclpy.try_shutdown()
        raise SystemExit(2) from None
    executor = make_executor()
    executor.add_node(node)
    try:
        executor.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        executor.shutdown()
        node.destroy_node()
        rclpy.try_shutdown()
