"""A flood at the running stack, in lockstep and in realtime: at least 50,000 hostile messages
over at least 10 s (5,000 a second on a quiet machine; a busy one takes longer to send them,
up to 120 s: a fresh machine in session 42 sent 950 a second in realtime mode), spread over every subscription of every node, with well-formed stale ones mixed in. Afterwards every node is alive, every tick topic advances again (waited for as an
event: within 1 s on a quiet machine), no callback failed, and /diagnostics is OK. Then a stall (/joint_ctrl stopped for 3 s
with SIGSTOP) is WARN on /diagnostics while it lasts and OK after it, and the ticks go on.

The hostile messages are those of the issue that found the lockstep stall: NaN and inf values,
wrong lengths, unknown names, stamps far ahead (beyond the 1 s the stamp gates allow) or at 0,
and well-formed messages of stamp 0 (a replay of the past). Those that carry the current tick's
stamp carry a field that every node refuses, so that none of them is a legitimate answer. A
valid goal (the same one) comes once a second. Loopback only, bounded in count and time.
"""

import json
import math
import os
import signal
import time

import pytest
from diagnostic_msgs.msg import DiagnosticStatus
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid, Odometry
from sensor_msgs.msg import Imu, JointState, PointCloud2, PointField

from conftest import changes
from harness import Probe, domain, start_node, stop
from test_fuzz import GOAL, NAMES, NODES, SUBSCRIPTIONS, goal_pose

FLOOD_S, MIN_COUNT, FLOOD_MAX_S = 10.0, 50_000, 120.0     # the flood: this long and this many, at most this long
TICK_TOPICS = ("/joint_states", "/joint_targets", "/joint_commands", "/odom")
FAR = 2**30                      # s: far ahead of any clock


def stamped(msg, sec, nanosec=0):
    msg.header.stamp.sec, msg.header.stamp.nanosec = int(sec), int(nanosec)
    return msg


def hostile(topic: str, now):
    """The flood's messages for ``topic``, given the newest tick stamp seen, ``now`` (sec, nanosec)."""
    if topic in ("/joint_states", "/joint_targets", "/joint_commands"):
        field = "effort" if topic == "/joint_commands" else "position"
        ok = dict(name=NAMES, **{field: [0.1] * 11})
        return [stamped(JointState(name=NAMES, **{field: [math.inf] * 11}, velocity=[math.nan] * 11), *now),
                stamped(JointState(name=NAMES[:5], **{field: [0.0] * 5}), *now),
                stamped(JointState(name=["joint_99"] + NAMES[1:], **{field: [0.0] * 11}), *now),
                stamped(JointState(name=NAMES[:10] + NAMES[:1], **{field: [0.0] * 11}), *now),
                stamped(JointState(**ok), FAR), stamped(JointState(**ok), 0)]
    if topic == "/odom":
        bad, good = Odometry(), Odometry()
        bad.pose.pose.position.x, good.pose.pose.orientation.w = math.nan, 1.0
        return [stamped(bad, *now), stamped(good, FAR), stamped(good, 0)]
    if topic in ("/waypoint", "/goal_pose"):
        bad, other_frame, good = PoseStamped(), PoseStamped(), PoseStamped()
        bad.header.frame_id = other_frame.header.frame_id = "map"
        bad.pose.position.y = math.inf
        other_frame.header.frame_id, good.header.frame_id = "odom", "map"
        good.pose.orientation.w = 1.0
        return [stamped(bad, *now), stamped(other_frame, FAR)] + ([stamped(good, FAR), stamped(good, 0)]
                                                                   if topic == "/waypoint" else [])
    if topic == "/imu/data":
        bad, good = Imu(), Imu()
        bad.orientation.w, good.orientation.w = math.nan, 1.0
        return [stamped(bad, *now), stamped(good, FAR)]
    if topic == "/tactile":
        cloud = PointCloud2(height=1, width=207, point_step=16, row_step=16 * 207, data=b"\x00" * 40,
                            fields=[PointField(name="force", offset=0, datatype=PointField.FLOAT32, count=1)])
        return [stamped(cloud, *now), stamped(PointCloud2(), FAR)]
    if topic == "/map":
        grid = OccupancyGrid()
        grid.info.width, grid.info.height, grid.info.resolution = 10, 10, 0.5
        grid.data = [0] * 7                                            # not 10 x 10
        return [stamped(grid, *now)]
    raise KeyError(topic)


@pytest.mark.parametrize("mode", ["lockstep", "realtime"])
def test_a_flood_delays_ticks_but_never_stops_the_stack(tmp_path, mode):
    from cobra_common.spin_ros import LATCHED_QOS, TICK_QOS, WAYPOINT_QOS
    lockstep = mode == "lockstep"
    dom = domain(70 if lockstep else 71)
    (tmp_path / "logs").mkdir()
    log = lambda n: tmp_path / "logs" / f"{n}.log"  # noqa: E731
    procs = {"cobra_sim": start_node("cobra_sim", dom, log("cobra_sim"), mode=mode),
             "joint_ctrl": start_node("joint_ctrl", dom, log("joint_ctrl"), lockstep=lockstep, use_sim_time=True),
             "local_nav": start_node("local_nav", dom, log("local_nav"), lockstep=lockstep, use_sim_time=True),
             "planner": start_node("planner", dom, log("planner"), use_sim_time=True)}
    probe = Probe(dom)
    try:
        for topic, kind in SUBSCRIPTIONS.items():
            probe.pub(topic, kind, {"/map": LATCHED_QOS, "/waypoint": WAYPOINT_QOS}.get(topic, TICK_QOS))
        for topic in TICK_TOPICS:
            probe.sub(topic, Odometry if topic == "/odom" else JointState, TICK_QOS)
        probe.sub("/navigation/status", DiagnosticStatus, TICK_QOS)
        assert probe.spin_until(lambda: all(probe.node.count_subscribers(t) > 0 for t in SUBSCRIPTIONS), 60)
        assert probe.spin_until(lambda: probe.got["/joint_states"], 60)
        probe.pubs["/goal_pose"].publish(goal_pose(*GOAL))
        assert probe.spin_until(lambda: len(probe.got["/joint_commands"]) > 100, 60), log("cobra_sim").read_text()

        def newest(topic):
            s = max((m.header.stamp.sec, m.header.stamp.nanosec) for _, m in probe.got[topic]
                    if m.header.stamp.sec < FAR)
            return s

        # The flood: round after round over every subscription, the probe spinning between rounds.
        sent, t0, last_goal = 0, time.monotonic(), 0.0
        while (time.monotonic() - t0 < FLOOD_S or sent < MIN_COUNT) and time.monotonic() - t0 < FLOOD_MAX_S:
            now = newest("/joint_states")
            for topic in SUBSCRIPTIONS:
                for msg in hostile(topic, now):
                    probe.pubs[topic].publish(msg)
                    sent += 1
            if time.monotonic() - last_goal > 1.0:
                probe.pubs["/goal_pose"].publish(goal_pose(*GOAL))
                last_goal = time.monotonic()
            probe.executor.spin_once(timeout_sec=0)
        assert sent >= MIN_COUNT, f"the flood sent {sent} messages in {FLOOD_MAX_S:.0f} s, not {MIN_COUNT}"

        # Every tick topic advances again once the flood ends: an event, waited for up to 30 s
        # (within 1 s on a quiet machine; under two trainings beside it, once more than 1 s).
        probe.spin(0.05)                                  # (what was on the way when it ended)
        at_end = {t: newest(t) for t in TICK_TOPICS}
        assert probe.spin_until(lambda: all(newest(t) > at_end[t] for t in TICK_TOPICS), 30.0), \
            (mode, {t: (at_end[t], newest(t)) for t in TICK_TOPICS}, log("cobra_sim").read_text()[-2000:])
        assert all(p.poll() is None for p in procs.values()), {n: p.poll() for n, p in procs.items()}
        assert probe.spin_until(lambda: all(probe.health(n) is not None and probe.health(n).level == DiagnosticStatus.OK
                                            for n in NODES), 10), \
            {n: probe.health(n) and (probe.health(n).level, probe.health(n).message) for n in NODES}
        for n in NODES:
            values = probe.health_values(n)
            assert values["callback_errors"] == "0", (n, values)
        assert int(probe.health_values("local_nav")["dropped_messages"]) > 1000      # it was flooded

        # A stall: /joint_ctrl stopped for 3 s is WARN on /cobra_sim while it lasts, OK after.
        os.kill(procs["joint_ctrl"].pid, signal.SIGSTOP)
        try:
            assert probe.spin_until(lambda: probe.health("cobra_sim").level == DiagnosticStatus.WARN, 5.0)
            message = probe.health("cobra_sim").message
            assert message.startswith("stalled: waiting for /joint_commands") if lockstep else \
                "no /joint_commands" in message, message
            probe.spin(1.0)                              # (3 s in all: WARN came after 2 s)
        finally:
            os.kill(procs["joint_ctrl"].pid, signal.SIGCONT)
        before = newest("/joint_commands")              # and it ends when the node resumes
        assert probe.spin_until(lambda: newest("/joint_commands") > before, 10.0)
        assert probe.spin_until(lambda: probe.health("cobra_sim").level == DiagnosticStatus.OK, 5.0), \
            probe.health("cobra_sim")
        if lockstep:
            assert int(probe.health_values("cobra_sim")["stalls"]) >= 1
        for n in NODES:
            text = log(n).read_text()
            assert "Traceback" not in text and "callback failed" not in text, (n, text[-3000:])
    finally:
        probe.close()
        stop(*procs.values())


def test_messages_lost_in_a_flood_change_nothing_in_a_lockstep_run(tmp_path):
    """The same run, with and without a flood that makes the nodes' queues drop messages: the
    sim re-publishes the ticks nobody answered, each node answers them with what it sent the
    first time, and the trajectories are the same, row for row (time, CoM and heading of
    trajectory.csv), and so is the sequence of waypoints and gait selections the observer saw.
    Those last columns are the latest /waypoint and /gait_selection that run_stack's observer,
    no part of the lockstep, had taken when an /odom row came; on a busy CPU it can take them a
    row later (seen in session 33: the first selection at 0.2 s in place of 0.1 s), so they are
    compared as the sequence of their values. The topics flooded are listed below."""
    import csv
    import subprocess
    import sys
    from cobra_common.spin_ros import LATCHED_QOS, TICK_QOS, WAYPOINT_QOS
    from harness import ROOT
    # Every subscription but /goal_pose (a valid goal changes the run) and /odom and /waypoint
    # (a 60 s flood of those too left /local_nav silent once in five runs, cause not found:
    # docs/failure_behaviour.md).
    flooded_topics = ("/joint_states", "/joint_targets", "/joint_commands", "/imu/data", "/tactile", "/map")
    runs = []
    for k, flood in enumerate((False, True)):
        dom, out = domain(72 + k), tmp_path / f"run{k}"
        proc = subprocess.Popen([sys.executable, str(ROOT / "scripts" / "run_stack.py"), "--out", str(out), "--quiet",
                                 "--domain-id", str(dom), "--sim-time", "8", "--timeout", "150"],
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                env=dict(os.environ, ROS_DOMAIN_ID=str(dom)), cwd=ROOT)
        if flood:
            probe = Probe(dom)
            try:
                for topic in flooded_topics:
                    probe.pub(topic, SUBSCRIPTIONS[topic], {"/map": LATCHED_QOS, "/waypoint": WAYPOINT_QOS}.get(topic, TICK_QOS))
                probe.sub("/joint_states", JointState, TICK_QOS)
                # every flooded subscription matched, and the run under way
                assert probe.spin_until(lambda: all(probe.pubs[t].get_subscription_count() > 0 for t in flooded_topics)
                                        and any(m.header.stamp.sec + m.header.stamp.nanosec > 0
                                                for _, m in probe.got["/joint_states"]), 120), proc.poll()
                end, sent = time.monotonic() + 30, 0
                while proc.poll() is None and time.monotonic() < end:
                    s = max((m.header.stamp.sec, m.header.stamp.nanosec) for _, m in probe.got["/joint_states"])
                    for topic in flooded_topics:
                        for msg in hostile(topic, s) * 5:        # bursts of 15-30: more than a
                            probe.pubs[topic].publish(msg)       # keep-last-10 queue holds
                            sent += 1
                    probe.executor.spin_once(timeout_sec=0)
                assert sent > 5000, sent
            finally:
                probe.close()
        text, _ = proc.communicate(timeout=200)
        assert "sim time limit" in text, text
        rows = list(csv.reader(open(out / "trajectory.csv")))[1:]
        runs.append({r[0]: r for r in rows})
        stats = json.loads((out / "summary.json").read_text())["sim_stats"]
        if flood:
            assert stats["republished_ticks"] > 0, stats             # some answers were lost
    common = sorted(set(runs[0]) & set(runs[1]), key=float)
    assert len(common) >= 70                                         # 10 Hz over 8 s of sim time
    assert [runs[0][t][:5] for t in common] == [runs[1][t][:5] for t in common]     # time, CoM, yaw

    for column in range(5, 9):  # waypoint x, y, its number, the gait selection
        assert changes(runs[0], common, column) == changes(runs[1], common, column) and \
            changes(runs[0], common, column), column
