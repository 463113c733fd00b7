"""Hostile messages at every subscription of every node, and random parameter sets at every
node, against a running stack (realtime, so that it ticks on its own). Afterwards every node
is alive, the tick topics still run at their rate, and valid commands are still obeyed.

What a message can carry is bounded by its type (rclpy refuses a string in a float field), so
the fuzz covers what a typed publisher can send: NaN, inf and huge values, wrong lengths,
unknown, missing and repeated joint names, stamps far ahead or going back, malformed point
clouds and maps. /clock is left out: it is rclpy's own TimeSource, not a node's callback.
"""

import math
import os
import time

import pytest
from geometry_msgs.msg import PoseStamped
from hypothesis import HealthCheck, given, settings, strategies as st
from nav_msgs.msg import OccupancyGrid, Odometry
from rcl_interfaces.msg import ParameterType
from rcl_interfaces.srv import GetParameters, ListParameters, SetParameters
from rclpy.parameter import Parameter
from sensor_msgs.msg import Imu, JointState, PointCloud2, PointField

from harness import Probe, domain, start_node, stop

NAMES = [f"joint_{i}" for i in range(1, 12)]
NODES = ("cobra_sim", "joint_ctrl", "local_nav", "planner")
# Every subscription of the nodes: topic -> (type, QoS name)
SUBSCRIPTIONS = {"/joint_states": JointState, "/joint_targets": JointState, "/joint_commands": JointState,
                 "/odom": Odometry, "/waypoint": PoseStamped, "/goal_pose": PoseStamped, "/imu/data": Imu,
                 "/tactile": PointCloud2, "/map": OccupancyGrid}
FUZZ = settings(max_examples=60, deadline=None, suppress_health_check=list(HealthCheck), database=None)

floats = st.one_of(st.floats(allow_nan=True, allow_infinity=True, width=64),
                   st.sampled_from([0.0, -0.0, 1e308, -1e308, 5e-324, math.nan, math.inf, -math.inf]))
stamps = st.tuples(st.integers(0, 2**31 - 1), st.integers(0, 999_999_999))


@pytest.fixture(scope="module")
def stack(tmp_path_factory):
    """The four nodes, realtime, started one by one (not by run_stack.py, which would end the
    run at the first goal the fuzz puts in a wall), and a goal across the cave."""
    from cobra_common.spin_ros import LATCHED_QOS, TICK_QOS, WAYPOINT_QOS
    from diagnostic_msgs.msg import DiagnosticStatus
    out = tmp_path_factory.mktemp("fuzz")
    (out / "logs").mkdir()
    dom = domain(60)
    procs = {"cobra_sim": start_node("cobra_sim", dom, out / "logs" / "cobra_sim.log", mode="realtime"),
             "joint_ctrl": start_node("joint_ctrl", dom, out / "logs" / "joint_ctrl.log", lockstep=False,
                                      use_sim_time=True),
             "local_nav": start_node("local_nav", dom, out / "logs" / "local_nav.log", lockstep=False,
                                     use_sim_time=True),
             "planner": start_node("planner", dom, out / "logs" / "planner.log", use_sim_time=True)}
    pids = {n: p.pid for n, p in procs.items()}
    probe = Probe(dom)
    for topic, kind in SUBSCRIPTIONS.items():
        probe.pub(topic, kind, {"/map": LATCHED_QOS, "/waypoint": WAYPOINT_QOS}.get(topic, TICK_QOS))
    for topic in ("/joint_states", "/joint_targets", "/joint_commands"):
        probe.sub(topic, JointState, TICK_QOS)
    probe.sub("/navigation/status", DiagnosticStatus, TICK_QOS)
    assert probe.spin_until(lambda: all(probe.node.count_subscribers(t) > 0 for t in SUBSCRIPTIONS), 60)
    assert probe.spin_until(lambda: len(probe.got["/joint_states"]) > 100, 60)
    probe.pubs["/goal_pose"].publish(goal_pose(*GOAL))
    assert probe.spin_until(lambda: len(probe.got["/joint_targets"]) > 100, 60)
    assert probe.spin_until(lambda: any(m.message.startswith("following") for _, m in probe.got["/navigation/status"]),
                            30), [m.message for _, m in probe.got["/navigation/status"]]
    yield probe, pids, out
    probe.close()
    stop(*procs.values())


def far_goal():
    from cobra_sim.worlds import make_cave
    from cobra_bringup.stack_runner import choose_goal
    return choose_goal(make_cave(0), "far")


GOAL = far_goal()


def goal_pose(x, y):
    m = PoseStamped()
    m.header.frame_id = "map"
    m.pose.position.x, m.pose.position.y = float(x), float(y)
    m.pose.orientation.w = 1.0
    return m


def set_parameters(probe, node, params, timeout=10.0):
    client = probe.node.create_client(SetParameters, f"/{node}/set_parameters")
    assert client.wait_for_service(timeout_sec=timeout), node
    future = client.call_async(SetParameters.Request(parameters=[p.to_parameter_msg() for p in params]))
    assert probe.spin_until(future.done, timeout), f"/{node}/set_parameters did not answer"
    probe.node.destroy_client(client)
    return future.result().results


def get_parameter(probe, node, name):
    client = probe.node.create_client(GetParameters, f"/{node}/get_parameters")
    assert client.wait_for_service(timeout_sec=10.0), node
    future = client.call_async(GetParameters.Request(names=[name]))
    assert probe.spin_until(future.done, 10.0), f"/{node}/get_parameters did not answer"
    probe.node.destroy_client(client)
    value = future.result().values[0]
    return Parameter.from_parameter_msg(rclpy_parameter(name, value)).value


def rclpy_parameter(name, value):
    from rcl_interfaces.msg import Parameter as ParameterMsg
    return ParameterMsg(name=name, value=value)


def assert_healthy(probe, pids, out):
    """Alive, at rate, and obeying: what every fuzz test ends with."""
    dead = [n for n in NODES if not os.path.exists(f"/proc/{pids[n]}") or
            open(f"/proc/{pids[n]}/stat").read().rsplit(")", 1)[1].split()[0] == "Z"]
    assert not dead, (dead, [(out / "logs" / f"{n}.log").read_text()[-3000:] for n in dead])
    probe.spin(1.0)                                     # (recovery: a hostile stamp < 1 s ahead ages out)
    topics = ("/joint_states", "/joint_targets", "/joint_commands")
    for topic in topics:
        probe.got[topic].clear()

    def legit(topic):
        return [m for _, m in probe.got[topic] if list(m.name) == NAMES and len(m.position or m.effort) == 11]
    # the stack flows again: 100 well-formed messages on each topic (1 s at the nominal 100 Hz),
    # waited for as an event, so that a loaded machine is slower, not failing
    assert probe.spin_until(lambda: all(len(legit(t)) >= 100 for t in topics), 60), \
        {t: len(legit(t)) for t in topics}
    result = set_parameters(probe, "local_nav", [Parameter("policy", value="scripted_sidewinding")])
    assert result[0].successful, result[0].reason
    probe.got["/navigation/status"].clear()
    probe.pubs["/goal_pose"].publish(goal_pose(*GOAL))                # and a valid goal is planned
    assert probe.spin_until(lambda: any(m.message.startswith(("planning", "following", "replanned"))
                                        for _, m in probe.got["/navigation/status"]), 20), \
        [m.message for _, m in probe.got["/navigation/status"]]
    for name in NODES:                # every bad message was a named drop, never an exception
        text = (out / "logs" / f"{name}.log").read_text()
        assert "callback failed" not in text and "Traceback" not in text, text[-3000:]


def joint_states():
    return st.builds(lambda names, pos, vel, eff, stamp: (names, pos, vel, eff, stamp),
                     st.one_of(st.just(NAMES), st.just(NAMES[::-1]), st.lists(st.sampled_from(NAMES + ["x", ""]), max_size=14)),
                     st.lists(floats, max_size=14), st.lists(floats, max_size=14), st.lists(floats, max_size=14), stamps)


def build(topic, draw):
    kind = SUBSCRIPTIONS[topic]
    msg = kind()
    if kind is JointState:
        names, pos, vel, eff, stamp = draw(joint_states())
        msg.name, msg.position, msg.velocity, msg.effort = names, pos, vel, eff
    elif kind is Odometry:
        p = msg.pose.pose
        p.position.x, p.position.y, p.position.z = (draw(floats) for _ in range(3))
        p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w = (draw(floats) for _ in range(4))
        stamp = draw(stamps)
    elif kind is PoseStamped:
        msg.pose.position.x, msg.pose.position.y = draw(floats), draw(floats)
        msg.pose.orientation.z, msg.pose.orientation.w = draw(floats), draw(floats)
        stamp = draw(stamps)
    elif kind is Imu:
        o = msg.orientation
        o.x, o.y, o.z, o.w = (draw(floats) for _ in range(4))
        stamp = draw(stamps)
    elif kind is PointCloud2:
        n = draw(st.integers(0, 300))
        msg.height, msg.width = draw(st.integers(0, 3)), n
        msg.point_step = draw(st.integers(0, 40))
        msg.fields = [PointField(name=draw(st.sampled_from(["x", "force", "link", "?"])),
                                 offset=draw(st.integers(0, 40)), datatype=draw(st.integers(0, 9)), count=1)
                      for _ in range(draw(st.integers(0, 6)))]
        msg.data = draw(st.binary(max_size=6000))
        stamp = draw(stamps)
    else:                                              # OccupancyGrid
        w, h = draw(st.integers(0, 40)), draw(st.integers(0, 40))
        msg.info.width, msg.info.height, msg.info.resolution = w, h, draw(st.floats(-1.0, 2.0, width=32))
        msg.info.origin.position.x = draw(floats)
        msg.data = draw(st.lists(st.integers(-128, 127), max_size=2000))
        stamp = draw(stamps)
    msg.header.stamp.sec, msg.header.stamp.nanosec = stamp
    return msg


@pytest.mark.parametrize("topic", [t for t in SUBSCRIPTIONS if t != "/map"] + ["/map"])
def test_hostile_messages_leave_every_node_alive_at_rate_and_obeying(stack, topic):
    probe, pids, out = stack
    if topic == "/tactile":             # /local_nav reads the taxels only while a policy uses them
        assert set_parameters(probe, "local_nav", [Parameter("policy", value="adaptive")])[0].successful
        probe.spin(1.5)
    sent = []

    @FUZZ
    @given(st.data())
    def fuzz(data):
        msg = build(topic, data.draw)
        probe.pubs[topic].publish(msg)
        sent.append(1)
        probe.spin(0.005)

    fuzz()
    assert len(sent) >= 30
    assert_healthy(probe, pids, out)


hostile_values = st.one_of(st.booleans(), st.integers(-2**63, 2**63 - 1), floats, st.text(max_size=20),
                           st.lists(floats, min_size=1, max_size=12), st.lists(st.integers(-5, 5), min_size=1, max_size=12),
                           st.lists(st.text(max_size=5), min_size=1, max_size=3), st.sampled_from(
                               ["adaptive", "sac", "rj", "moonwalk", "", "scripted_tumbling", "../../etc/passwd"]))


@pytest.mark.parametrize("node", NODES)
def test_random_parameter_sets_are_applied_or_refused_with_a_reason(stack, node):
    probe, pids, out = stack
    client = probe.node.create_client(ListParameters, f"/{node}/list_parameters")
    assert client.wait_for_service(timeout_sec=10)
    future = client.call_async(ListParameters.Request())
    assert probe.spin_until(future.done, 10)
    names = list(future.result().result.names)
    probe.node.destroy_client(client)
    assert names
    outcomes = {"applied": 0, "refused": 0}

    @FUZZ
    @given(name=st.one_of(st.sampled_from(names), st.text(min_size=1, max_size=12)), value=hostile_values)
    def fuzz(name, value):
        if name == "use_sim_time":
            return                      # flipping the clock source is legal and not what this tests
        try:
            param = Parameter(name, value=value)
        except (TypeError, ValueError):
            return                      # not a ROS parameter value at all
        if param.type_ == ParameterType.PARAMETER_NOT_SET:
            return
        before = get_parameter(probe, node, name) if name in names else None
        (result,) = set_parameters(probe, node, [param])
        if result.successful:
            outcomes["applied"] += 1
        else:
            assert result.reason, (name, value)         # a refusal always says why
            if before is not None:                      # and the old value stays
                assert repr(get_parameter(probe, node, name)) == repr(before), (name, value, result.reason)  # (NaN too)
            outcomes["refused"] += 1

    fuzz()
    assert outcomes["refused"] > 0
    # Put back what the fuzz may have changed, from the node's config file, then check it all.
    import yaml
    from harness import CONFIG, WS
    defaults = yaml.safe_load((WS / CONFIG[node]).read_text())[node]["ros__parameters"]
    dynamic = [Parameter(k, value=v) for k, v in defaults.items()]
    set_parameters(probe, node, dynamic)                # read-only ones are refused, and unchanged anyway
    time.sleep(0.5)
    assert_healthy(probe, pids, out)
