"""LocalNav: /local_nav's ROS-free core (policy steps, the CPG bank, swaps)."""

import numpy as np
import pytest

from cobra_local_nav.local_nav import LocalNav
from cobra_local_nav.observation import NavObservation
from cobra_local_nav.policy_registry import PolicyError


def obs(x=0.0, goal_y=3.0):
    return NavObservation(x, 0.0, 0.1, 0.0, 0.0, goal_y, 0.0, np.zeros(11), np.array([1.0, 0, 0, 0]),
                          np.zeros((0, 207), np.float32))


def test_targets_follow_the_cpg_inside_the_joint_range():
    core = LocalNav("scripted_sidewinding", joint_range=0.3)
    assert not core.started
    core.policy_step(obs())
    x = np.stack([core.tick() for _ in range(200)])
    assert x.shape == (200, 11) and np.abs(x).max() <= 0.3 + 1e-12
    assert np.ptp(x, axis=0).min() > 0.1                 # every joint oscillates
    assert core.selection.shape == (11,) and not core.touch


def test_a_swap_waits_for_the_next_policy_step_and_a_bad_one_keeps_the_policy():
    core = LocalNav("scripted_sidewinding")
    core.policy_step(obs())
    with pytest.raises(PolicyError):
        core.swap("no_such_policy")
    assert core.pending is None and core.policy_name == "scripted_sidewinding"
    core.swap("scripted_tumbling")
    assert core.policy_name == "scripted_sidewinding"     # until the next policy step
    core.policy_step(obs())
    assert core.policy_name == "scripted_tumbling" and core.pending is None


def test_a_joint_target_policy_is_held_between_its_own_policy_steps():
    """rj-like: targets instead of CPG inputs, at the policy's own period."""
    from cobra_local_nav.policy_registry import Decision
    core = LocalNav("scripted_sidewinding", joint_range=1.0)
    core.policy_step(obs())

    class Targets:
        period, touch = 0.1, False

        def decide(self, o):
            z = np.zeros(11)
            return Decision(z, z, np.zeros(10), z, np.zeros(11, np.uint8), targets=np.linspace(-2, 2, 11))
    core.pending = ("targets", Targets())
    assert core.due(500_000_000) and not core.due(100_000_000)     # the running policy's 0.5 s
    core.policy_step(obs())
    assert core.due(100_000_000) and not core.due(150_000_000)
    for _ in range(3):
        assert core.tick() == pytest.approx(np.clip(np.linspace(-2, 2, 11), -1, 1))


def test_the_bank_runs_the_phases_the_policy_was_trained_with():
    """An Adaptor policy trained on the shared-phase bank gets one (and a swap to a policy of
    the other kind rebuilds it); joint j follows channel j of its gait."""
    from cobra_local_nav.policy_registry import Decision
    m = 2

    class TwoGaits:
        touch = False

        def __init__(self, phase):
            self.phase = phase

        def decide(self, o):
            R, om = np.ones((m, 11)), np.stack([np.full(11, 2.0), np.full(11, 5.0)])
            rows = np.array([0, 1] * 5 + [0])
            return Decision(R, om, np.full((m, 10), 0.5), np.zeros((m, 11)), rows.astype(np.uint8), rows=rows)
    core = LocalNav("scripted_sidewinding")
    core.pending = ("two", TwoGaits("shared"))
    core.policy_step(obs())
    assert core.cpg.m == 2 and core.cpg.phase == "shared"
    x = np.stack([core.tick() for _ in range(100)])
    assert np.ptp(core.cpg.phi, axis=0) == pytest.approx(np.zeros(11))      # one phase per joint
    assert np.ptp(x, axis=0).min() > 0.5
    core.pending = ("two", TwoGaits("independent"))
    core.policy_step(obs())
    assert core.cpg.phase == "independent"


# ---------------------------------------------------------------- the schedule (update)
T = 10_000_000          # a 10 ms control tick, ns
POSE, WAYPOINT = (0.0, 0.0, 0.1, 0.0), (0.0, 3.0, 0.0)


def test_lockstep_a_policy_tick_waits_for_its_odom_and_waypoint_and_then_answers_in_order():
    core = LocalNav("scripted_sidewinding")
    core.put("states", 0, np.zeros(11))
    answers, wait = core.update()
    assert answers == [] and wait.policy_step and "/odom and /waypoint stamped t=0.00 s" in wait.what
    core.put("odom", 0, POSE)
    assert "/waypoint" in core.update()[1].what and "/odom" not in core.update()[1].what
    core.put("waypoint", 0, WAYPOINT)
    for k in (1, 2, 3):                                   # ticks between policy steps need nothing more
        core.put("states", k * T, np.zeros(11))
    answers, wait = core.update()
    assert wait is None and [a.ns for a in answers] == [0, T, 2 * T, 3 * T]
    assert answers[0].selection is not None and all(a.selection is None for a in answers[1:])
    assert all(np.abs(a.targets).max() <= 1.5708 for a in answers) and core.started


def test_lockstep_a_lost_tick_is_waited_for_and_a_tick_that_comes_again_is_seen():
    core = LocalNav("scripted_sidewinding")
    for ns in (0, T):
        core.put("states", ns, np.zeros(11))
    core.put("odom", 0, POSE)
    core.put("waypoint", 0, WAYPOINT)
    assert [a.ns for a in core.update()[0]] == [0, T]
    assert core.comes_again(T) and not core.comes_again(2 * T)
    core.put("states", 3 * T, np.zeros(11))               # tick 2 was lost on the way
    answers, wait = core.update()
    assert answers == [] and "/joint_states stamped t=0.02 s" in wait.what and not wait.policy_step
    assert core.comes_again(3 * T)                        # held, not answered: the sim re-sends it
    core.put("states", 2 * T, np.zeros(11))
    assert [a.ns for a in core.update()[0]] == [2 * T, 3 * T]


def test_lockstep_an_odom_between_policy_steps_waits_for_the_planners_answer():
    core = LocalNav("scripted_sidewinding")
    core.put("states", 0, np.zeros(11))
    core.put("odom", 0, POSE)
    core.put("waypoint", 0, WAYPOINT)
    core.update()
    core.put("states", 10 * T, np.zeros(11))
    core.put("odom", 10 * T, POSE)
    for k in range(1, 10):
        core.put("states", k * T, np.zeros(11))
    answers, wait = core.update()
    assert len(answers) == 9 and "/waypoint stamped t=0.10 s" in wait.what
    core.put("waypoint", 10 * T, WAYPOINT)
    assert [a.ns for a in core.update()[0]] == [10 * T]


def test_free_running_a_stale_input_holds_the_posture_until_a_policy_step_has_them_all():
    core = LocalNav("scripted_sidewinding", lockstep=False, input_timeout=0.2)
    posture = np.linspace(-0.2, 0.2, 11)
    core.put("states", 0, np.zeros(11))
    assert core.update()[0][0].holding == ("/odom", "/waypoint")           # nothing yet: hold
    core.put("odom", T, POSE)
    core.put("waypoint", T, WAYPOINT)
    core.put("states", T, np.zeros(11))
    assert core.update()[0][0].selection is not None                        # the first policy step
    for k in range(2, 50):
        core.put("states", k * T, np.zeros(11))
    core.update()
    core.put("states", 50 * T, posture)                                     # a policy tick, odom 0.49 s old
    a = core.update()[0][0]
    assert a.holding == ("/odom", "/waypoint") and a.targets == pytest.approx(posture)
    core.put("states", 51 * T, np.zeros(11))
    assert core.update()[0][0].targets == pytest.approx(posture)            # held between policy steps
    core.put("odom", 99 * T, POSE)
    core.put("waypoint", 99 * T, WAYPOINT)
    for k in range(52, 101):
        core.put("states", k * T, np.zeros(11))
    last = core.update()[0][-1]
    assert last.ns == 100 * T and last.selection is not None and not last.holding


def test_tactile_points_give_the_observation_the_taxel_positions_too():
    """/tactile's points (x, y, z, force per taxel) reach the policy as the forces and, beside
    them, the positions of the same frames (the links' contact forces need both); forces alone
    leave no positions."""
    core = LocalNav("scripted_sidewinding")
    points = np.zeros((207, 4), np.float32)
    for k in range(3):
        points[:, :3], points[:, 3] = k, 10.0 + k
        core.put("tactile", k * T, points.copy())
    got = core.observation(2 * T, POSE, WAYPOINT)
    assert got.tactile.shape == (3, 207) and got.tactile[:, 0].tolist() == [10.0, 11.0, 12.0]
    assert got.taxel_xyz.shape == (3, 207, 3) and got.taxel_xyz[:, 0, 0].tolist() == [0.0, 1.0, 2.0]
    core = LocalNav("scripted_sidewinding")
    core.put("tactile", 0, np.full(207, 5.0, np.float32))
    got = core.observation(0, POSE, WAYPOINT)
    assert got.tactile.shape == (1, 207) and got.taxel_xyz.shape == (0, 207, 3)


def test_lockstep_a_node_started_again_mid_run_decides_on_the_newest_taxels_before_its_first_tick():
    """Started again at a tick that carries no /tactile of its own (the skin comes every other
    tick), a touch-reading policy's first step takes the newest frame before it, or with none
    before it the first one after, instead of waiting for ever; its later policy steps wait for
    the taxels stamped t as before."""
    from cobra_local_nav.policy_registry import Decision

    class Touch:
        touch = True

        def decide(self, o):
            self.seen = o.tactile
            z = np.zeros(11)
            return Decision(z, z, np.zeros(10), z, np.zeros(11, np.uint8))
    core = LocalNav("scripted_sidewinding")
    core.policy = Touch()
    first = 817 * T                                        # odd: the last /tactile was at 816 T
    core.put("tactile", first - T, np.full(207, 3.0, np.float32))
    for topic, value in (("states", np.zeros(11)), ("odom", POSE), ("waypoint", WAYPOINT), ("imu", np.array([1.0, 0, 0, 0]))):
        core.put(topic, first, value)
    answers, wait = core.update()
    assert wait is None and [a.ns for a in answers] == [first] and answers[0].selection is not None
    assert core.policy.seen.shape == (1, 207) and core.policy.seen[0, 0] == 3.0
    due = 850 * T                                          # the next policy tick (0.5 s)
    core.put("tactile", due - T, np.full(207, 4.0, np.float32))
    for k in range(818, 851):
        core.put("states", k * T, np.zeros(11))
    for topic, value in (("odom", POSE), ("waypoint", WAYPOINT), ("imu", np.array([1.0, 0, 0, 0]))):
        core.put(topic, due, value)
    answers, wait = core.update()
    assert answers[-1].ns == due - T and wait.policy_step and "/tactile stamped t=8.50 s" in wait.what
    core = LocalNav("scripted_sidewinding")
    core.policy = Touch()
    core.put("tactile", first + T, np.full(207, 5.0, np.float32))      # only the tick after it came
    for topic, value in (("states", np.zeros(11)), ("odom", POSE), ("waypoint", WAYPOINT), ("imu", np.array([1.0, 0, 0, 0]))):
        core.put(topic, first, value)
    answers, wait = core.update()
    assert [a.ns for a in answers] == [first] and core.policy.seen[:, 0].tolist() == [5.0]
