"""Shared by the reliability tests: start single nodes as processes, and a probe node that
publishes at them and watches what they publish (its own rclpy context, in its own domain)."""

from __future__ import annotations

import os
import signal
import subprocess
import time
from pathlib import Path

import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from rclpy.executors import SingleThreadedExecutor

ROOT = Path(__file__).resolve().parents[2]
WS = ROOT / "ros_ws" / "install"
EXES = {"cobra_sim": "cobra_sim/lib/cobra_sim/cobra_sim_node",
        "joint_ctrl": "cobra_joint_ctrl/lib/cobra_joint_ctrl/joint_ctrl_node",
        "local_nav": "cobra_local_nav/lib/cobra_local_nav/local_nav_node",
        "planner": "cobra_planner/lib/cobra_planner/planner_node"}
CONFIG = {"cobra_sim": "cobra_sim/share/cobra_sim/config/cobra_sim.yaml",
          "joint_ctrl": "cobra_joint_ctrl/share/cobra_joint_ctrl/config/pid.yaml",
          "local_nav": "cobra_local_nav/share/cobra_local_nav/config/local_nav.yaml",
          "planner": "cobra_planner/share/cobra_planner/config/planner.yaml"}


def domain(offset: int) -> int:
    return 1 + (int(os.environ["ROS_DOMAIN_ID"]) + offset) % 100


def start_node(name: str, dom: int, log: Path, **params) -> subprocess.Popen:
    args = [str(WS / EXES[name]), "--ros-args", "--params-file", str(WS / CONFIG[name])]
    for k, v in params.items():
        args += ["-p", f"{k}:={str(v).lower() if isinstance(v, bool) else v}"]
    env = dict(os.environ, ROS_DOMAIN_ID=str(dom), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
    return subprocess.Popen(args, stdout=open(log, "w"), stderr=subprocess.STDOUT, env=env, start_new_session=True)


def stop(*procs) -> None:
    for p in procs:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGINT)
    for p in procs:
        try:
            p.wait(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait(timeout=10)


class Probe:
    """A test node: ``pub(topic, type, qos)``, ``sub(topic, type, qos)`` (messages kept in
    ``got[topic]`` with their arrival time), ``spin_until(cond, timeout)``; /diagnostics is
    always watched (``health(node)``: the newest DiagnosticStatus a node published)."""

    def __init__(self, dom: int):
        from cobra_common.spin_ros import TICK_QOS
        self.ctx = rclpy.Context()
        rclpy.init(context=self.ctx, domain_id=dom)
        self.node = rclpy.create_node("reliability_probe", context=self.ctx)
        self.executor = SingleThreadedExecutor(context=self.ctx)
        self.executor.add_node(self.node)
        self.got: dict[str, list] = {}
        self.pubs: dict[str, object] = {}
        self.sub("/diagnostics", DiagnosticArray, TICK_QOS)

    def pub(self, topic, kind, qos):
        self.pubs[topic] = self.node.create_publisher(kind, topic, qos)
        return self.pubs[topic]

    def sub(self, topic, kind, qos):
        self.got[topic] = []
        self.node.create_subscription(kind, topic, lambda m: self.got[topic].append((time.monotonic(), m)), qos)

    def spin(self, seconds: float) -> None:
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.executor.spin_once(timeout_sec=0.02)

    def spin_until(self, cond, timeout: float = 30.0) -> bool:
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            self.executor.spin_once(timeout_sec=0.02)
            if cond():
                return True
        return False

    def health(self, node: str):
        for _, arr in reversed(self.got["/diagnostics"]):
            for s in arr.status:
                if s.name == node:
                    return s
        return None

    def health_values(self, node: str) -> dict:
        s = self.health(node)
        return {kv.key: kv.value for kv in s.values} if s is not None else {}

    def close(self) -> None:
        self.executor.shutdown()
        self.node.destroy_node()
        rclpy.shutdown(context=self.ctx)
