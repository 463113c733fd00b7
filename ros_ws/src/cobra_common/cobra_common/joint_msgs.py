"""The stamped JointState that the controllers answer a tick with (/joint_targets from
/local_nav, /joint_commands from /joint_ctrl): the contract's joint names and one field."""

from __future__ import annotations

from sensor_msgs.msg import JointState

from cobra_common.contract import JOINT_NAMES
from cobra_common.tick_sync import split_ns


def joint_answer(ns: int, field: str, values) -> JointState:
    """JointState stamped ``ns`` with ``field`` ("position" or "effort") set to ``values``."""
    if field not in ("position", "effort"):
        raise ValueError(f"joint_answer: field 'position' or 'effort', got {field!r}")
    out = JointState()
    out.header.stamp.sec, out.header.stamp.nanosec = split_ns(ns)
    out.name = JOINT_NAMES
    setattr(out, field, [float(v) for v in values])
    return out
