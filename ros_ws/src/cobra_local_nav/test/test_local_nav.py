"""LocalNav: /local_nav's ROS-free core (policy steps, the CPG bank, swaps)."""

import numpy as np
import pytest

from cobra_local_nav.local_nav import LocalNav
from cobra_local_nav.observation import NavObservation
from cobra_local_nav.policies import PolicyError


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
    from cobra_local_nav.policies import Decision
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
    from cobra_local_nav.policies import Decision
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
