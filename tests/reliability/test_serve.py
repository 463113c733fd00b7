"""run_stack.py --serve: the stack stays up and takes goals from /goal_pose, as a user's node
would send them. A goal that is reached, a malformed one, one in a wall and one off the map
each end that goal (the malformed one is refused and the current goal stays); the stack lives
on, follows the next valid goal, and stops cleanly on SIGTERM with every outcome in goals.jsonl."""

import json
import math
import os
import signal
import subprocess
import sys

from diagnostic_msgs.msg import DiagnosticStatus
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry

from harness import ROOT, Probe, domain


def goal(x, y, frame="map"):
    m = PoseStamped()
    m.header.frame_id = frame
    m.pose.position.x, m.pose.position.y = float(x), float(y)
    m.pose.orientation.w = 1.0
    return m


def test_serve_mode_outlives_failed_and_hostile_goals(tmp_path):
    from cobra_common.spin_ros import TICK_QOS
    from cobra_sim.worlds import make_cave
    from test_stack import short_goal
    world = make_cave(0)
    rows, cols = world.blocks.shape
    rock = lambda r, c: not (0 <= r < rows and 0 <= c < cols) or world.blocks[r, c] != 0  # noqa: E731
    wall = next(world.block_center(r, c) for r in range(rows) for c in range(cols)    # inside the rock
                if all(rock(r + dr, c + dc) for dr in (-1, 0, 1) for dc in (-1, 0, 1)))
    near = short_goal()
    dom = domain(80)
    proc = subprocess.Popen([sys.executable, str(ROOT / "scripts" / "run_stack.py"), "--serve", "--quiet",
                             "--out", str(tmp_path), "--domain-id", str(dom)],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            env=dict(os.environ, ROS_DOMAIN_ID=str(dom)), cwd=ROOT)
    probe = Probe(dom)
    try:
        send = probe.pub("/goal_pose", PoseStamped, TICK_QOS)
        probe.sub("/navigation/status", DiagnosticStatus, TICK_QOS)
        probe.sub("/odom", Odometry, TICK_QOS)
        # the planner and run_stack's observer both listen
        assert probe.spin_until(lambda: probe.node.count_subscribers("/goal_pose") >= 2, 90), proc.poll()

        def said(prefix, timeout, naming=""):
            """A status that starts with ``prefix`` (and holds ``naming``) comes within ``timeout`` s.
            (The planner says its last outcome again once a second: ``naming`` tells two failures apart.)"""
            probe.got["/navigation/status"].clear()
            return probe.spin_until(lambda: any(m.message.startswith(prefix) and naming in m.message
                                                for _, m in probe.got["/navigation/status"]), timeout)

        assert said("waiting for a goal", 30)
        send.publish(goal(*near))
        assert said("goal reached", 240), [m.message for _, m in probe.got["/navigation/status"]][-5:]
        send.publish(goal(math.nan, 1.0))                                  # malformed: refused
        assert said("refused a goal", 10)
        send.publish(goal(10.0, 10.0, frame="odom"))                       # not in the map frame: refused
        assert said("refused a goal", 10)
        send.publish(goal(*wall))                                          # in a wall: fails, the robot holds
        assert said("failed", 10, naming="is lethal")
        send.publish(goal(1e4, -1e4))                                      # off the map: fails
        assert said("failed", 10, naming="outside the")
        assert proc.poll() is None                                         # the stack lives on
        probe.got["/odom"].clear()
        send.publish(goal(*world.default_start()))                         # and follows the next goal
        assert said(("planning", "following"), 20)
        assert probe.spin_until(lambda: len(probe.got["/odom"]) > 20, 30)  # sim time goes on
    finally:
        probe.close()
        if proc.poll() is None:
            proc.send_signal(signal.SIGTERM)
        text, _ = proc.communicate(timeout=60)
    assert proc.returncode == 0, text
    outcomes = [json.loads(line) for line in (tmp_path / "goals.jsonl").read_text().splitlines()]
    # Lines come in the order the goals closed. A malformed goal is closed as it arrives, while
    # the reached goal's "goal reached" comes on another topic (/navigation/status) and may be
    # taken after it: so the goals are compared in the order they were sent.
    outcomes.sort(key=lambda g: g["sent_sim_time_s"])
    assert [g["outcome"] for g in outcomes] == ["reached", "refused", "refused", "failed", "failed"], outcomes
    assert outcomes[0]["goal"] == list(near) and outcomes[1]["reason"] == "the pose is not finite", outcomes
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["serve"] and summary["reason"] == "SIGTERM" and summary["success"]
    assert summary["goals"]["current_goal"]["goal"] == list(world.default_start())
    assert summary["node_exits"] == [] and "stalls" in summary
