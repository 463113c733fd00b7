"""JointCtrl: /joint_ctrl's ROS-free core (the PID and its schedule: lockstep pairing, the
realtime hold on stale targets)."""

import numpy as np
import pytest

from cobra_joint_ctrl.joint_ctrl import JointCtrl
from cobra_joint_ctrl.pid import JointPID, load_gains

N = 11
T = 10_000_000          # a 10 ms tick, ns


def ctrl(**kw) -> JointCtrl:
    return JointCtrl(JointPID(N, load_gains(N)), **kw)


def states(q=0.0):
    return np.full(N, q), np.zeros(N)


def test_lockstep_tick_t_pairs_with_the_targets_of_the_tick_before_and_the_first_with_its_own():
    c = ctrl(lockstep=True, delay=1)
    c.put("states", 0, states())
    answers, wait = c.update()
    assert answers == [] and (wait.tick, wait.key) == (0, 0) and "t=0.00 s" in wait.what
    c.put("targets", 0, (np.full(N, 0.5), None))
    answers, wait = c.update()
    assert [a.ns for a in answers] == [0] and wait is None and np.all(answers[0].effort > 0)
    c.put("states", T, states())                  # pairs with targets(0), already in
    c.put("targets", T, (np.full(N, -0.5), None))
    answers, _ = c.update()
    assert [a.ns for a in answers] == [T] and np.all(answers[0].effort > 0)
    c.put("states", 2 * T, states())              # now with targets(T): toward -0.5
    assert np.all(c.update()[0][0].effort < 0)
    assert c.comes_again(2 * T) and not c.comes_again(T)


def test_lockstep_without_delay_each_tick_waits_for_its_own_targets():
    c = ctrl(lockstep=True, delay=0)
    c.put("targets", 0, (np.zeros(N), None))
    c.put("states", 0, states())
    assert len(c.update()[0]) == 1
    c.put("states", T, states())
    answers, wait = c.update()
    assert answers == [] and wait.key == T
    c.put("targets", T, (np.zeros(N), None))
    assert [a.ns for a in c.update()[0]] == [T]


def test_the_core_runs_the_pid_it_was_given():
    """The same inputs through the core and through the PID alone give the same efforts."""
    c, pid = ctrl(lockstep=True, delay=1), JointPID(N, load_gains(N))
    rng = np.random.default_rng(0)
    targets = rng.uniform(-1, 1, (20, N))
    got, want = [], []
    for k in range(20):
        q, qd = rng.uniform(-1, 1, N), rng.uniform(-1, 1, N)
        c.put("states", k * T, (q, qd))
        c.put("targets", k * T, (targets[k], None))
        got.append(c.update()[0][0].effort)
        want.append(pid.update(targets[k - 1 if k else 0], q, qd, 0.01))
    assert np.array_equal(np.array(got), np.array(want))


def test_realtime_stale_targets_hold_the_measured_posture_until_fresh_ones_come():
    c = ctrl(lockstep=False, command_timeout=0.2)
    c.put("targets", 0, (np.full(N, 0.3), None))
    c.put("states", 0, states())
    assert c.update()[0][0].hold is None
    posture = np.linspace(-0.4, 0.4, N)
    c.put("states", 30 * T, (posture, np.zeros(N)))          # targets 0.3 s old: stale
    a = c.update()[0][0]
    assert a.hold == "stale" and np.array_equal(c.hold_posture, posture)
    c.put("states", 31 * T, states(1.0))
    a = c.update()[0][0]
    assert a.hold is None and np.all(a.effort[posture < 1.0] < 0)   # toward the held posture, not the stale 0.3
    c.put("targets", 32 * T, (np.zeros(N), None))
    c.put("states", 32 * T, states())
    assert c.update()[0][0].hold == "fresh" and c.hold_posture is None


def test_bad_delay_is_refused():
    with pytest.raises(ValueError, match="target_delay_ticks"):
        ctrl(delay=2)
