"""Validation of what arrives on a subscription (ROS-free; every node uses it).

The models are ros2_controllers' forward_command_controller and pid_controller: a message
that does not fit is dropped, whole, with a reason that names the topic and the field, and
the controller goes on with what it had. ``BadMessage`` carries that reason; the node turns
it into a throttled warning and a drop count (cobra_common.health_ros).

- ``joint_array``: a JointState field as an array in contract order (joint_1..joint_11).
  Names given in another order are reordered by name (what ros2_control's
  JointStateBroadcaster consumers do); unknown, missing or repeated names are refused; an
  empty name list means contract order.
- ``finite``: NaN or inf anywhere in a field is refused (where NaN does not mean "no data").
- ``StampGate``: per topic, a stamp older than the newest one accepted (beyond a tolerance)
  or further than ``max_future_ns`` ahead of the node's clock is refused. The same stamp
  again is accepted: the lockstep sim republishes tick t while it waits for an answer.
"""

from __future__ import annotations

import math

import numpy as np


class BadMessage(ValueError):
    """A message to drop: ``topic`` and ``field`` name what was wrong, ``why`` says how."""

    def __init__(self, topic: str, field: str, why: str):
        super().__init__(f"{topic}: {field}: {why}; dropped")
        self.topic, self.field, self.why = topic, field, why


def as_array(topic: str, field: str, values, size: int | None = None) -> np.ndarray:
    """A float array of ``values`` (of ``size`` elements when given), or BadMessage."""
    try:
        a = np.asarray(values, dtype=float)
    except (TypeError, ValueError) as exc:
        raise BadMessage(topic, field, f"not numbers ({exc})") from None
    if a.ndim != 1 or (size is not None and a.size != size):
        raise BadMessage(topic, field, f"expected {size} values, got {a.size}")
    return a


def finite(topic: str, field: str, a: np.ndarray) -> np.ndarray:
    bad = ~np.isfinite(a)
    if bad.any():
        raise BadMessage(topic, field, f"non-finite value at index {int(np.argmax(bad))} ({a[bad][0]})")
    return a


def joint_order(topic: str, names, expected: list[str]) -> np.ndarray | None:
    """Indices that put a message's joints in ``expected`` order, or None for "already in
    order" (also for an empty name list); BadMessage for unknown, missing or repeated names."""
    names = list(names)
    if not names or names == expected:
        return None
    if len(set(names)) != len(names):
        raise BadMessage(topic, "name", f"repeated joint names {sorted(n for n in set(names) if names.count(n) > 1)}")
    unknown = [n for n in names if n not in expected]
    missing = [n for n in expected if n not in names]
    if unknown or missing:
        raise BadMessage(topic, "name", f"expected {expected[0]}..{expected[-1]}"
                         + (f"; unknown {unknown}" if unknown else "") + (f"; missing {missing}" if missing else ""))
    index = {n: i for i, n in enumerate(names)}
    return np.array([index[n] for n in expected])


def joint_array(topic: str, field: str, values, order: np.ndarray | None, size: int,
                allow_nan: bool = False, required: bool = True) -> np.ndarray | None:
    """The field as ``size`` floats in contract order. An empty field is None unless
    ``required``; NaN is kept when ``allow_nan`` ("no data"), inf never is."""
    if len(values) == 0 and not required:
        return None
    a = as_array(topic, field, values, size)
    if order is not None:
        a = a[order]
    if allow_nan:
        if np.isinf(a).any():
            raise BadMessage(topic, field, f"infinite value at index {int(np.argmax(np.isinf(a)))}")
        return a
    return finite(topic, field, a)


def finite_values(topic: str, **fields: float) -> None:
    """BadMessage naming the first non-finite scalar field."""
    for name, v in fields.items():
        if not math.isfinite(v):
            raise BadMessage(topic, name, f"non-finite ({v})")


class StampGate:
    """Refuses stamps that go backwards per topic, or lie far ahead of the node's clock."""

    def __init__(self, max_future_ns: int = 1_000_000_000, backwards_tolerance_ns: int = 0):
        self.max_future_ns, self.tolerance_ns = int(max_future_ns), int(backwards_tolerance_ns)
        self.newest: dict[str, int] = {}

    def check(self, topic: str, ns: int, now_ns: int | None) -> int:
        """``ns`` if it passes; BadMessage otherwise. ``now_ns`` None: the node has no clock,
        and only the order is checked. 0 is a clock too (use_sim_time before the first /clock:
        a stamp far ahead of it would otherwise pass, and every later one would go back from it;
        a node started mid-run takes its stamps from its first /clock on, which the lockstep sim
        re-publishes with a waiting tick)."""
        if ns < 0:
            raise BadMessage(topic, "header.stamp", f"negative stamp {ns} ns")
        if now_ns is not None and ns > now_ns + self.max_future_ns:
            raise BadMessage(topic, "header.stamp", f"t={ns / 1e9:.3f} s lies {(ns - now_ns) / 1e9:.3f} s "
                             f"ahead of the clock (limit {self.max_future_ns / 1e9:g} s)")
        last = self.newest.get(topic)
        if last is not None and ns < last - self.tolerance_ns:
            raise BadMessage(topic, "header.stamp", f"t={ns / 1e9:.3f} s goes back from t={last / 1e9:.3f} s")
        self.newest[topic] = ns if last is None else max(ns, last)
        return ns

    def forget(self, topic: str | None = None) -> None:
        """Accept any order again (all topics, or one): after a clock reset."""
        if topic is None:
            self.newest.clear()
        else:
            self.newest.pop(topic, None)
