"""Contract topics of the running stack, read through the workspace's ros2 CLI and a probe."""

import os
import subprocess
import time

import pytest
import yaml

from conftest import ROOT
from test_stack import domain, start_stack

CONTRACT = {"/clock": "rosgraph_msgs/msg/Clock", "/joint_states": "sensor_msgs/msg/JointState",
            "/imu/data": "sensor_msgs/msg/Imu", "/tactile": "sensor_msgs/msg/PointCloud2",
            "/odom": "nav_msgs/msg/Odometry", "/map": "nav_msgs/msg/OccupancyGrid",
            "/goal_pose": "geometry_msgs/msg/PoseStamped", "/plan": "nav_msgs/msg/Path",
            "/waypoint": "geometry_msgs/msg/PoseStamped", "/navigation/status": "diagnostic_msgs/msg/DiagnosticStatus",
            "/joint_targets": "sensor_msgs/msg/JointState", "/joint_commands": "sensor_msgs/msg/JointState",
            "/local_nav/gait_selection": "std_msgs/msg/UInt8MultiArray"}
# Messages per second of sim time (BRIEF §3, and /odom at cobra_sim.yaml's odom_rate).
RATES = {"/clock": 100, "/joint_states": 100, "/imu/data": 100, "/tactile": 50, "/odom": 20,
         "/joint_targets": 100, "/joint_commands": 100, "/local_nav/gait_selection": 2}


@pytest.fixture(scope="module")
def stack(tmp_path_factory):
    dom = domain(10)
    out = tmp_path_factory.mktemp("stack")
    # Realtime at 2x: lockstep would reach the far goal (and end the run) before the last test.
    proc = start_stack(out, "--goal", "far", "--mode", "realtime", "--rtf", 2, "--timeout", 240, dom=dom)
    env = dict(os.environ, ROS_DOMAIN_ID=str(dom))
    deadline = time.monotonic() + 120
    while True:                              # until the robot is moving
        try:
            echo = ros2(env, "topic", "echo", "/odom", "--once", "--field", "header.stamp.sec", timeout=30)
        except subprocess.TimeoutExpired:    # (a loaded machine, the sim still starting): try again
            echo = None
        if echo is not None and echo.returncode == 0 and int(echo.stdout.split()[0]) >= 2:
            break
        assert time.monotonic() < deadline and proc.poll() is None, "the stack did not come up"
    yield env
    proc.terminate()
    proc.communicate(timeout=60)


def ros2(env, *args, timeout=30):
    return subprocess.run(["ros2", *args], capture_output=True, text=True, env=env, timeout=timeout, cwd=ROOT)


def test_topic_list_has_the_contract(stack):
    # Without ros2cli's daemon every call discovers the graph anew; on a loaded machine one
    # call can end before the sim's endpoints are in (4 quick tries once missed /map with
    # both cores busy), so up to 8 tries are allowed, a second apart.
    for _ in range(8):
        listed = ros2(stack, "topic", "list", "-t")
        assert listed.returncode == 0, listed.stderr
        lines = dict(line.split(" ", 1) for line in listed.stdout.splitlines())
        if all(topic in lines for topic in CONTRACT):
            break
        time.sleep(1.0)
    for topic, kind in CONTRACT.items():
        assert lines.get(topic) == f"[{kind}]", (topic, listed.stdout)
    wanted = {"/cobra_sim", "/joint_ctrl", "/local_nav", "/planner"}
    for _ in range(8):                       # the same discovery race as for the topics
        nodes = set(ros2(stack, "node", "list").stdout.split())
        if wanted <= nodes:
            break
        time.sleep(1.0)
    assert wanted <= nodes


@pytest.mark.parametrize("topic", ["/clock", "/joint_states", "/imu/data", "/tactile", "/odom", "/map",
                                   "/plan", "/waypoint", "/navigation/status", "/joint_targets",
                                   "/joint_commands", "/local_nav/gait_selection"])
def test_echo_returns_a_parseable_message(stack, topic):
    echo = ros2(stack, "topic", "echo", topic, "--once")
    assert echo.returncode == 0, echo.stderr
    msg = yaml.safe_load(echo.stdout.split("\n---")[0])
    assert isinstance(msg, dict) and msg
    if topic == "/tactile":
        assert msg["width"] == 207 and [f["name"] for f in msg["fields"]] == ["x", "y", "z", "force", "link"]
    if topic == "/joint_states":
        assert msg["name"] == [f"joint_{i}" for i in range(1, 12)] and len(msg["effort"]) == 11


def test_rates_in_sim_time(stack):
    """Rates from the stamps (median spacing), so a probe that falls behind still measures them."""
    import numpy as np
    import rclpy
    from rclpy.node import Node
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from cobra_sim.ros2_cli import message_class
    os.environ["ROS_DOMAIN_ID"] = stack["ROS_DOMAIN_ID"]
    rclpy.init()
    node = Node("rate_probe")
    stamps = {t: [] for t in RATES if t != "/local_nav/gait_selection"}
    qos = QoSProfile(depth=200, reliability=ReliabilityPolicy.RELIABLE)
    for topic in stamps:
        def record(msg, topic=topic):
            t = msg.clock if topic == "/clock" else msg.header.stamp
            stamps[topic].append(t.sec + t.nanosec * 1e-9)
        node.create_subscription(message_class(CONTRACT[topic]), topic, record, qos)
    end = time.monotonic() + 6
    while time.monotonic() < end:
        rclpy.spin_once(node, timeout_sec=0.05)
    node.destroy_node()
    rclpy.shutdown()
    for topic, values in stamps.items():
        assert len(values) > 20, topic
        spacing = float(np.median(np.diff(np.unique(values))))
        assert 1.0 / spacing == pytest.approx(RATES[topic], rel=0.01), (topic, spacing)


def test_policy_swap(stack):
    ok = ros2(stack, "param", "set", "/local_nav", "policy", "scripted_lateral_rolling")
    assert ok.returncode == 0 and "Set parameter successful" in ok.stdout
    bad = ros2(stack, "param", "set", "/local_nav", "policy", "moonwalk")
    assert bad.returncode == 1 and "unknown policy 'moonwalk'" in bad.stdout
    assert "scripted_lateral_rolling" in ros2(stack, "param", "get", "/local_nav", "policy").stdout
    time.sleep(3)                         # a policy step or more of sim time
    gaits = yaml.safe_load(ros2(stack, "topic", "echo", "/local_nav/gait_selection", "--once").stdout.split("---")[0])
    assert gaits["data"] == [1] * 11       # lateral_rolling is gait 1 of config/gaits.yaml
    learned = ros2(stack, "param", "set", "/local_nav", "policy", "M4")      # a shipped gait of the library
    assert learned.returncode == 0, learned.stdout
    time.sleep(3)
    gaits = yaml.safe_load(ros2(stack, "topic", "echo", "/local_nav/gait_selection", "--once").stdout.split("---")[0])
    assert gaits["data"] == [3] * 11       # M4 is gait 3 of the library
    gains = ros2(stack, "param", "set", "/joint_ctrl", "kp", "2000.0")
    assert gains.returncode == 1 and "outside" in gains.stdout
