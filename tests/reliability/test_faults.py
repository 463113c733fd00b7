"""Fault injection, one node at a time: the watchdogs and status of README "Failure behaviour"."""


import numpy as np
from diagnostic_msgs.msg import DiagnosticStatus
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid, Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState

from harness import Probe, domain, start_node, stop

NAMES = [f"joint_{i}" for i in range(1, 12)]
ERROR, WARN, OK = DiagnosticStatus.ERROR, DiagnosticStatus.WARN, DiagnosticStatus.OK


def stamp(msg, t):
    msg.header.stamp.sec, msg.header.stamp.nanosec = int(t), int(round((t % 1) * 1e9))
    return msg


def joint_state(t, q=None):
    return stamp(JointState(name=NAMES, position=list(q if q is not None else np.zeros(11)),
                            velocity=[0.0] * 11, effort=[0.0] * 11), t)


def odom(t, x=0.0, y=0.0):
    m = Odometry()
    m.pose.pose.position.x, m.pose.pose.position.y = float(x), float(y)
    m.pose.pose.orientation.w = 1.0
    return stamp(m, t)


def waypoint(t, x, y):
    m = PoseStamped()
    m.header.frame_id = "map"
    m.pose.position.x, m.pose.position.y = float(x), float(y)
    m.pose.orientation.w = 1.0
    return stamp(m, t)


def level_of(probe, node):
    s = probe.health(node)
    return None if s is None else s.level


def test_joint_ctrl_commands_zero_effort_and_reports_error_when_joint_states_stop(tmp_path):
    from cobra_common.spin_ros import TICK_QOS
    dom = domain(40)
    ctrl = start_node("joint_ctrl", dom, tmp_path / "ctrl.log", lockstep=False, state_timeout=0.5)
    probe = Probe(dom)
    try:
        states = probe.pub("/joint_states", JointState, TICK_QOS)
        targets = probe.pub("/joint_targets", JointState, TICK_QOS)
        probe.sub("/joint_commands", JointState, TICK_QOS)
        assert probe.spin_until(lambda: probe.node.count_subscribers("/joint_states") > 0, 30)
        t = 0.0

        def feed(seconds, until=lambda: False):
            """Feed targets and states for ``seconds`` s, or until ``until()``; what it says then."""
            nonlocal t
            for _ in range(int(seconds / 0.01)):
                t += 0.01
                targets.publish(stamp(JointState(name=NAMES, position=[0.3] * 11), t))
                states.publish(joint_state(t))
                probe.spin(0.01)
                if until():
                    return True
            return until()

        healthy = lambda: level_of(probe, "joint_ctrl") == OK   # noqa: E731  (/diagnostics comes once a second)
        feed(1.5)
        assert feed(10.0, until=healthy), probe.health("joint_ctrl")
        assert max(abs(e) for e in probe.got["/joint_commands"][-1][1].effort) > 1.0     # it drives to 0.3 rad
        assert probe.spin_until(lambda: level_of(probe, "joint_ctrl") == ERROR, 5), (tmp_path / "ctrl.log").read_text()
        assert "no /joint_states" in probe.health("joint_ctrl").message
        probe.got["/joint_commands"].clear()   # (PID answers to the last states may come until the ERROR)
        assert probe.spin_until(lambda: len(probe.got["/joint_commands"]) >= 3, 5)
        assert all(e == 0.0 for _, m in probe.got["/joint_commands"] for e in m.effort)   # zero effort
        feed(1.5)                                                                        # the data returns
        assert feed(10.0, until=healthy) and ctrl.poll() is None, probe.health("joint_ctrl")
        assert max(abs(e) for e in probe.got["/joint_commands"][-1][1].effort) > 1.0
    finally:
        probe.close()
        stop(ctrl)


def test_a_diverging_simulation_is_reported_put_back_and_counted(tmp_path):
    """max_qacc at its floor (10 m/s², about g) makes the first ticks count as diverged."""
    from cobra_common.spin_ros import TICK_QOS
    dom = domain(41)
    sim = start_node("cobra_sim", dom, tmp_path / "sim.log", mode="realtime", world="terrain", terrain="T3",
                     max_qacc=10.0)
    probe = Probe(dom)
    try:
        probe.sub("/clock", Clock, TICK_QOS)
        assert probe.spin_until(lambda: int(probe.health_values("cobra_sim").get("divergences", 0)) >= 1, 40), \
            (tmp_path / "sim.log").read_text()[-2000:]
        assert level_of(probe, "cobra_sim") == WARN and "diverged" in probe.health("cobra_sim").message
        n = len(probe.got["/clock"])
        probe.spin(2.0)
        clocks = [c.clock.sec + c.clock.nanosec * 1e-9 for _, c in probe.got["/clock"]]
        assert len(clocks) > n + 50 and all(b > a for a, b in zip(clocks, clocks[1:]))   # time runs on, never back
        assert sim.poll() is None
    finally:
        probe.close()
        stop(sim)


def test_local_nav_holds_the_posture_when_waypoints_stop_and_resumes_when_they_return(tmp_path):
    from cobra_common.spin_ros import TICK_QOS, WAYPOINT_QOS
    dom = domain(42)
    # The scripted gait reads the pose alone, which is all this test feeds (/odom, /joint_states);
    # the default, a learned gait, also waits for /imu/data.
    nav = start_node("local_nav", dom, tmp_path / "nav.log", lockstep=False, input_timeout=0.5,
                     policy="scripted_sidewinding")
    probe = Probe(dom)
    posture = np.linspace(-0.2, 0.2, 11)
    try:
        pubs = {"states": probe.pub("/joint_states", JointState, TICK_QOS),
                "odom": probe.pub("/odom", Odometry, TICK_QOS),
                "waypoint": probe.pub("/waypoint", PoseStamped, WAYPOINT_QOS)}
        probe.sub("/joint_targets", JointState, TICK_QOS)
        assert probe.spin_until(lambda: probe.node.count_subscribers("/waypoint") > 0, 30)
        t = 0.0

        def run(seconds, with_waypoint, until=lambda: False):
            """Feed the inputs for ``seconds`` s, or until ``until()``; what it says then."""
            nonlocal t
            for _ in range(int(round(seconds / 0.01))):
                t = round(t + 0.01, 2)
                pubs["states"].publish(joint_state(t, posture))
                if round(t * 100) % 5 == 0:
                    pubs["odom"].publish(odom(t))
                    if with_waypoint:
                        pubs["waypoint"].publish(waypoint(t, 5.0, 0.0))
                probe.spin(0.01)
                if until():
                    return True
            return until()

        def holding():
            s = probe.health("local_nav")
            return s is not None and s.level == WARN and "no fresh /waypoint" in s.message

        run(3.0, True)
        moving = np.array([m.position for _, m in probe.got["/joint_targets"][-50:]])
        assert moving.std(axis=0).max() > 0.05                       # the gait runs
        run(2.0, False)                                             # the planner goes quiet
        assert run(10.0, False, until=holding), probe.health("local_nav")
        run(1.0, False)
        held = np.array([m.position for _, m in probe.got["/joint_targets"][-50:]])
        assert np.allclose(held, posture)                            # it holds the measured posture
        run(2.0, True)
        assert run(10.0, True, until=lambda: level_of(probe, "local_nav") == OK) and nav.poll() is None, \
            probe.health("local_nav")
        run(1.0, True)
        again = np.array([m.position for _, m in probe.got["/joint_targets"][-50:]])
        assert again.std(axis=0).max() > 0.05                        # and walks on
    finally:
        probe.close()
        stop(nav)


def test_planner_reports_a_goal_in_a_wall_and_lost_localization_and_recovers(tmp_path):
    from cobra_common.spin_ros import LATCHED_QOS, TICK_QOS
    dom = domain(43)
    planner = start_node("planner", dom, tmp_path / "planner.log", odom_timeout=0.5)
    probe = Probe(dom)
    try:
        cost = np.zeros((40, 80), np.int8)
        cost[0, :] = cost[-1, :] = cost[:, 0] = cost[:, -1] = 100
        cost[10:30, 30:50] = 100                                     # a 10 m x 10 m block of wall
        grid = OccupancyGrid()
        grid.header.frame_id = "map"
        grid.info.resolution, grid.info.width, grid.info.height = 0.5, 80, 40
        grid.info.origin.orientation.w = 1.0
        grid.data = cost.ravel().tolist()
        probe.pub("/map", OccupancyGrid, LATCHED_QOS).publish(grid)
        goal, odom_pub = probe.pub("/goal_pose", PoseStamped, TICK_QOS), probe.pub("/odom", Odometry, TICK_QOS)
        probe.sub("/navigation/status", DiagnosticStatus, TICK_QOS)
        assert probe.spin_until(lambda: probe.node.count_subscribers("/odom") > 0, 30)
        t = 0.0

        def feed(seconds, x=3.0, y=3.0, until=lambda: False):
            """Feed /odom for ``seconds`` s, or until ``until()``; what it says then."""
            nonlocal t
            for _ in range(int(seconds / 0.05)):
                t += 0.05
                odom_pub.publish(odom(t, x, y))
                probe.spin(0.05)
                if until():
                    return True
            return until()

        def status():
            return probe.got["/navigation/status"][-1][1] if probe.got["/navigation/status"] else None

        def code(s):
            return {kv.key: kv.value for kv in s.values}.get("error_code")

        feed(1.0)
        goal.publish(waypoint(0, 20.0, 10.0))                        # the middle of the wall block
        assert probe.spin_until(lambda: status() is not None and status().level == ERROR, 10)
        assert code(status()) == "206" and "is lethal" in status().message, status()   # GOAL_OCCUPIED
        goal.publish(waypoint(0, 35.0, 15.0))                        # a free cell
        assert feed(10.0, until=lambda: status().level == OK and status().message.startswith(("following", "planning"))), \
            status()
        assert probe.spin_until(lambda: status().level == ERROR, 5)  # /odom stops
        assert code(status()) == "214" and "localization lost" in status().message
        assert feed(10.0, until=lambda: status().level == OK) and planner.poll() is None, status()
    finally:
        probe.close()
        stop(planner)


def test_a_node_given_an_unknown_or_bad_parameter_does_not_start_and_says_why(tmp_path):
    """A typo in a params file or a -p override would otherwise be ignored in silence."""
    dom = domain(44)
    for node, params, said in (("planner", {"goal_tolerence": 0.3}, "unknown parameter(s) goal_tolerence"),
                               ("local_nav", {"policy": "moonwalk"}, "unknown policy 'moonwalk'"),
                               ("cobra_sim", {"mode": "sometimes"}, "mode: expected 'lockstep' or 'realtime'")):
        log = tmp_path / f"{node}.log"
        proc = start_node(node, dom, log, **params)
        assert proc.wait(timeout=60) == 2, log.read_text()
        assert said in log.read_text(), log.read_text()
