"""SimStepper: /cobra_sim's ROS-free schedule (lockstep steps on the command of t alone;
realtime holds the newest command, then the posture when it goes stale; what each tick publishes)."""

import numpy as np
import pytest

from cobra_joint_ctrl.pid import JointPID, load_gains
from cobra_sim.core import CobraSim
from cobra_sim.stepper import STALE_NS, SimStepper


def stepper(world, mode, **kw):
    sim = CobraSim(world)
    sim.reset(0.0, 0.0, 0.0)
    return SimStepper(sim, mode, odom_rate=20.0, hold=JointPID(11, load_gains(11)), **kw)   # every 5th tick


def test_lockstep_steps_on_the_command_of_the_tick_due_and_nothing_else(flat_world):
    s = stepper(flat_world, "lockstep")
    t0 = s.tick()
    assert (t0.ns, t0.odom, t0.tactile) == (0, True, True)
    assert s.update() is None                              # no command yet: the sim waits
    assert not s.put(s.tick_ns, np.zeros(11))              # not the tick due
    assert s.update() is None and s.ticks == 0
    assert s.put(0, np.zeros(11))
    t1 = s.update()
    assert t1.ns == s.tick_ns and (t1.odom, t1.tactile) == (False, False) and t1.diverged is None
    assert s.update() is None                              # the command of t0 does not step t1
    flags = []
    for _ in range(9):
        s.put(s.now_ns, np.zeros(11))
        t = s.update()
        flags.append((t.odom, t.tactile))
    assert [k for k, (o, _) in enumerate(flags, 2) if o] == [5, 10]
    assert [k for k, (_, c) in enumerate(flags, 2) if c] == [2, 4, 6, 8, 10]


def test_realtime_holds_the_newest_command_then_the_posture_when_it_goes_stale(flat_world):
    s = stepper(flat_world, "realtime")
    first = s.update()                                     # nothing yet: stale from the start
    assert first.hold == "stale" and s.ticks == 1
    s.put(s.now_ns, np.full(11, 0.5))
    assert s.update().hold == "fresh"
    assert not s.put(0, np.zeros(11))                      # older than the one held
    held = s.command
    for _ in range(STALE_NS // s.tick_ns):                 # fresh while at most 50 ms old
        assert s.update().hold is None and s.command is held
    assert s.update().hold == "stale"                      # 50 ms of sim time without a command


def test_bad_mode_and_a_realtime_stepper_without_a_hold_are_refused(flat_world):
    sim = CobraSim(flat_world)
    with pytest.raises(ValueError, match="mode"):
        SimStepper(sim, "fast")
    with pytest.raises(ValueError, match="hold"):
        SimStepper(sim, "realtime")
