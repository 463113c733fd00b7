"""Validation of incoming messages (cobra_common.msg_checks)."""

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from cobra_common.msg_checks import BadMessage, StampGate, finite_values, joint_array, joint_order

NAMES = [f"joint_{i}" for i in range(1, 12)]


def test_joints_given_by_name_in_another_order_are_reordered():
    shuffled = NAMES[::-1]
    order = joint_order("/t", shuffled, NAMES)
    values = np.arange(11.0)[::-1]                       # value i belongs to joint_{i+1}
    assert joint_array("/t", "position", values, order, 11).tolist() == list(range(11))
    assert joint_order("/t", NAMES, NAMES) is None and joint_order("/t", [], NAMES) is None


@pytest.mark.parametrize("names, why", [(NAMES[:10], "missing"), (NAMES[:10] + ["elbow"], "unknown"),
                                        (NAMES[:10] + ["joint_1"], "repeated")])
def test_unknown_missing_or_repeated_names_are_refused(names, why):
    with pytest.raises(BadMessage, match=why) as exc:
        joint_order("/joint_targets", names, NAMES)
    assert exc.value.topic == "/joint_targets" and exc.value.field == "name"


def test_wrong_size_and_non_finite_fields_name_the_field():
    with pytest.raises(BadMessage, match=r"/j: velocity: expected 11 values, got 3; dropped"):
        joint_array("/j", "velocity", [0.0] * 3, None, 11)
    with pytest.raises(BadMessage, match="index 4"):
        joint_array("/j", "position", [0.0] * 4 + [math.nan] + [0.0] * 6, None, 11)
    kept = joint_array("/j", "effort", [math.nan] + [0.0] * 10, None, 11, allow_nan=True)
    assert math.isnan(kept[0])                           # NaN: "no data", where the field allows it
    with pytest.raises(BadMessage, match="infinite"):
        joint_array("/j", "effort", [math.inf] + [0.0] * 10, None, 11, allow_nan=True)
    assert joint_array("/j", "velocity", [], None, 11, required=False) is None
    with pytest.raises(BadMessage, match="pose.position.y"):
        finite_values("/odom", **{"pose.position.x": 1.0, "pose.position.y": math.inf})


def test_stamps_that_go_back_or_lie_ahead_are_refused():
    gate = StampGate(max_future_ns=1_000_000_000)
    assert gate.check("/a", 100, None) == 100
    assert gate.check("/a", 100, None) == 100            # the same tick again (lockstep republish)
    with pytest.raises(BadMessage, match="goes back"):
        gate.check("/a", 99, None)
    assert gate.check("/b", 5, None) == 5                # per topic
    with pytest.raises(BadMessage, match="ahead of the clock"):
        gate.check("/a", 3_000_000_000, 1_000_000_000)
    with pytest.raises(BadMessage, match="ahead of the clock"):
        gate.check("/d", 3_000_000_000, 0)                  # sim time 0 (no /clock yet) is a clock
    assert gate.check("/d", 3_000_000_000, None) == 3_000_000_000   # no clock at all: order only
    with pytest.raises(BadMessage, match="negative"):
        gate.check("/c", -1, None)


hostile = st.lists(st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-2**70, 2**70),
                             st.text(max_size=3), st.none()), max_size=15)


@settings(max_examples=300, deadline=None)
@given(values=hostile, names=st.lists(st.sampled_from(NAMES + ["x", ""]), max_size=13))
def test_any_input_either_passes_as_11_finite_floats_or_is_a_bad_message(values, names):
    try:
        a = joint_array("/j", "position", values, joint_order("/j", names, NAMES), 11)
    except BadMessage:
        return
    assert a.shape == (11,) and np.all(np.isfinite(a))
