"""Stamp bookkeeping for the lockstep protocol (ROS-free; shared by every node).

In lockstep mode each control tick t is a stamp, an integer number of nanoseconds of sim time.
The sim publishes the state stamped t and steps only once /joint_commands stamped t are in;
/local_nav answers /joint_states(t) with /joint_targets(t), and /joint_ctrl answers the pair
(/joint_states(t), /joint_targets(t)) with /joint_commands(t). Messages on different topics
may arrive in any order, so each node keeps what it got by stamp until the set it needs for
one tick is complete. ``StampBuffer`` is that store.
"""

from __future__ import annotations


def stamp_ns(stamp) -> int:
    """builtin_interfaces/Time (anything with sec and nanosec) -> integer nanoseconds."""
    return int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec)


def split_ns(ns: int) -> tuple[int, int]:
    """Integer nanoseconds -> (sec, nanosec)."""
    return divmod(int(ns), 1_000_000_000)


class StampBuffer:
    """Latest messages per topic keyed by stamp, keeping at most ``depth`` stamps per topic."""

    def __init__(self, topics: list[str], depth: int = 64):
        self.depth = depth
        self.store: dict[str, dict[int, object]] = {t: {} for t in topics}

    def put(self, topic: str, ns: int, msg) -> None:
        slot = self.store[topic]
        slot[ns] = msg
        while len(slot) > self.depth:
            del slot[min(slot)]

    def get(self, topic: str, ns: int):
        return self.store[topic].get(ns)

    def stamps(self, topic: str, after: int | None = None, upto: int | None = None) -> list[int]:
        """The stamps held for ``topic``, oldest first: those > ``after`` and <= ``upto`` if given."""
        return sorted(k for k in self.store[topic]
                      if (after is None or k > after) and (upto is None or k <= upto))

    def latest(self, topic: str):
        """(stamp, msg) of the newest message on ``topic``, or (None, None)."""
        slot = self.store[topic]
        if not slot:
            return None, None
        ns = max(slot)
        return ns, slot[ns]

    def drop_before(self, ns: int) -> None:
        for slot in self.store.values():
            for old in [k for k in slot if k < ns]:
                del slot[old]
