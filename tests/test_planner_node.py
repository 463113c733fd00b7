"""/planner as a process: a map and a goal in, a plan and waypoints out, waypoints that
advance as a fake /odom moves, a replan when the robot strays, and ERROR for a goal it
cannot reach, after which the node still answers."""

import math
import os
import subprocess
import time

import numpy as np
import pytest
import rclpy
from diagnostic_msgs.msg import DiagnosticStatus
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid, Odometry, Path
from rclpy.executors import SingleThreadedExecutor

from conftest import ROOT
from test_stack import domain

WS = ROOT / "ros_ws" / "install"


def corridor():
    """40 m x 20 m at 0.5 m: walls round the edge and a wall across x = 20 m, open at the top."""
    cost = np.zeros((40, 80), np.int8)
    cost[0, :] = cost[-1, :] = cost[:, 0] = cost[:, -1] = 100
    cost[:30, 39:41] = 100
    msg = OccupancyGrid()
    msg.header.frame_id = "map"
    msg.info.resolution, msg.info.width, msg.info.height = 0.5, 80, 40
    msg.info.origin.orientation.w = 1.0
    msg.data = cost.ravel().tolist()
    return msg


@pytest.fixture
def planner(tmp_path):
    from cobra_common.spin_ros import LATCHED_QOS, TICK_QOS
    dom = domain(20)
    env = dict(os.environ, ROS_DOMAIN_ID=str(dom))
    cfg = WS / "cobra_planner" / "share" / "cobra_planner" / "config" / "planner.yaml"
    proc = subprocess.Popen([str(WS / "cobra_planner" / "lib" / "cobra_planner" / "planner_node"), "--ros-args",
                             "--params-file", str(cfg), "-p", "replan_distance:=2.0"],
                            stdout=open(tmp_path / "planner.log", "w"), stderr=subprocess.STDOUT, env=env)
    ctx = rclpy.Context()
    rclpy.init(context=ctx, domain_id=dom)
    node = rclpy.create_node("planner_test", context=ctx)
    got = {"plan": [], "waypoint": [], "status": []}
    node.create_subscription(Path, "/plan", lambda m: got["plan"].append(m), LATCHED_QOS)
    node.create_subscription(PoseStamped, "/waypoint", lambda m: got["waypoint"].append(m), TICK_QOS)
    node.create_subscription(DiagnosticStatus, "/navigation/status", lambda m: got["status"].append(m), TICK_QOS)
    pubs = {"map": node.create_publisher(OccupancyGrid, "/map", LATCHED_QOS),
            "goal": node.create_publisher(PoseStamped, "/goal_pose", TICK_QOS),
            "odom": node.create_publisher(Odometry, "/odom", TICK_QOS)}

    executor = SingleThreadedExecutor(context=ctx)
    executor.add_node(node)

    def spin_until(cond, timeout=15.0):
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            executor.spin_once(timeout_sec=0.05)
            if cond():
                return True
        return False

    # /odom and /goal_pose are sent once (volatile): each waits until the planner's subscription is in
    assert spin_until(lambda: all(node.count_subscribers(t) > 0 for t in ("/odom", "/map", "/goal_pose"))
                      and all(p.get_subscription_count() > 0 for p in pubs.values()), 30), \
        (tmp_path / "planner.log").read_text()
    yield node, pubs, got, spin_until, proc, tmp_path
    executor.shutdown()
    node.destroy_node()
    rclpy.shutdown(context=ctx)
    proc.terminate()
    proc.wait(timeout=20)


def odom(t, x, y):
    msg = Odometry()
    msg.header.stamp.sec, msg.header.stamp.nanosec = int(t), int(round((t % 1) * 1e9))
    msg.header.frame_id = "odom"
    msg.pose.pose.position.x, msg.pose.pose.position.y = float(x), float(y)
    msg.pose.pose.orientation.w = 1.0
    return msg


def goal(x, y):
    msg = PoseStamped()
    msg.header.frame_id = "map"
    msg.pose.position.x, msg.pose.position.y = float(x), float(y)
    msg.pose.orientation.w = 1.0
    return msg


def test_plan_waypoints_replan_and_unreachable_goal(planner):
    node, pubs, got, spin_until, proc, tmp = planner
    pubs["map"].publish(corridor())
    t, x, y = 0.05, 5.0, 5.0
    pubs["odom"].publish(odom(t, x, y))
    time.sleep(0.5)
    pubs["goal"].publish(goal(35.0, 5.0))
    assert spin_until(lambda: got["plan"] and got["waypoint"]), (tmp / "planner.log").read_text()
    plan = got["plan"][-1]
    assert len(plan.poses) > 10 and plan.header.frame_id == "map"
    end = plan.poses[-1].pose.position
    assert (end.x, end.y) == (35.0, 5.0)
    assert max(p.pose.position.y for p in plan.poses) > 15.0            # through the gap

    # Walk toward each waypoint; every /odom is answered with a /waypoint of the same stamp.
    seen, strayed = [], False
    for step in range(400):
        wp = got["waypoint"][-1].pose.position
        if not seen or seen[-1] != (wp.x, wp.y):
            seen.append((wp.x, wp.y))
        d = math.hypot(wp.x - x, wp.y - y)
        x, y = x + (wp.x - x) * min(1, 0.5 / max(d, 1e-9)), y + (wp.y - y) * min(1, 0.5 / max(d, 1e-9))
        if len(seen) == 3 and not strayed:                              # pushed off the path
            x, y, strayed = x + 3.0, y - 2.5, True
        t += 0.05
        n = len(got["waypoint"])
        pubs["odom"].publish(odom(t, x, y))
        assert spin_until(lambda: len(got["waypoint"]) > n, 10)
        stamp = got["waypoint"][-1].header.stamp
        assert (stamp.sec, stamp.nanosec) == (int(t), int(round((t % 1) * 1e9)))
        if got["status"] and got["status"][-1].message == "goal reached":
            break
    messages = [s.message for s in got["status"]]
    assert "goal reached" in messages, messages
    assert any(m.startswith("replanned (strayed") for m in messages), messages
    assert any(m.startswith("following") for m in messages)
    assert len(got["plan"]) >= 2                                        # the replan was published
    assert len(seen) >= 4
    values = {kv.key: kv.value for kv in got["status"][-1].values}
    assert values["error_code"] == "0" and "progress" in values and "distance_left" in values

    # A goal off the map: ERROR with its code; the node keeps answering (the robot holds).
    pubs["goal"].publish(goal(200.0, 5.0))
    assert spin_until(lambda: got["status"][-1].level == DiagnosticStatus.ERROR)
    err = got["status"][-1]
    assert "outside" in err.message and {kv.key: kv.value for kv in err.values}["error_code"] == "204"
    n = len(got["waypoint"])
    pubs["odom"].publish(odom(t + 0.05, x, y))
    assert spin_until(lambda: len(got["waypoint"]) > n)
    held = got["waypoint"][-1].pose.position
    assert (held.x, held.y) == (x, y) and proc.poll() is None


def test_a_goal_before_the_map_is_answered_with_the_plans_first_waypoint(planner):
    """The order of the failed lockstep run (/odom, then the goal, then /map): the /odom of t
    gets no waypoint while there is no map, and its first /waypoint, when the map comes, is the
    plan's, stamped t; not a hold at the robot's own pose, which /local_nav would take as the
    waypoint of t (the run would depend on which of /map and /goal_pose came first)."""
    node, pubs, got, spin_until, proc, tmp = planner
    pubs["odom"].publish(odom(0.0, 5.0, 5.0))
    time.sleep(0.5)
    pubs["goal"].publish(goal(35.0, 5.0))
    assert spin_until(lambda: any("waiting for /map" in s.message for s in got["status"])), \
        (tmp / "planner.log").read_text()
    assert not got["waypoint"]
    pubs["map"].publish(corridor())
    assert spin_until(lambda: got["waypoint"]), (tmp / "planner.log").read_text()
    first = got["waypoint"][0]
    assert (first.header.stamp.sec, first.header.stamp.nanosec) == (0, 0)
    assert math.hypot(first.pose.position.x - 5.0, first.pose.position.y - 5.0) > 1.0
    assert len(got["waypoint"]) == 1 and proc.poll() is None
