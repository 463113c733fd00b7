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
    """Messages per topic keyed by stamp, keeping at most ``depth`` stamps per topic. The first
    message of a stamp is kept: the same stamp again is a re-published tick (the same message)
    or a stray publisher's, which must not replace what the tick is answered with."""

    def __init__(self, topics: list[str], depth: int = 64):
        self.depth = depth
        self.store: dict[str, dict[int, object]] = {t: {} for t in topics}

    def put(self, topic: str, ns: int, msg) -> None:
        slot = self.store[topic]
        if ns in slot:
            return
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


class AnswerCache:
    """The answers a node published, by stamp (the last ``depth`` ticks).

    A lockstep tick that comes in again means that an answer to it was lost (the sim
    re-publishes a tick nobody answered, every 0.2 s): the node sends the answer it already
    computed again, rather than computing it twice, so that a run is the same, bit for bit,
    whether or not messages were lost and re-sent."""

    def __init__(self, depth: int = 8):
        self.depth = depth
        self.answers: dict[int, object] = {}

    def put(self, ns: int, msg) -> None:
        self.answers[ns] = msg
        while len(self.answers) > self.depth:
            del self.answers[min(self.answers)]

    def get(self, ns: int):
        return self.answers.get(ns)

    def upto(self, ns: int, count: int) -> list:
        """The last ``count`` answers stamped at or before ``ns``, oldest first."""
        return [self.answers[k] for k in sorted(k for k in self.answers if k <= ns)[-count:]]

    def clear(self) -> None:
        self.answers.clear()


OK_LEVEL, WARN_LEVEL, ERROR_LEVEL = 0, 1, 2       # diagnostic_msgs/DiagnosticStatus's levels


class StallClock:
    """How long a lockstep node has waited for the inputs of one tick, and what that makes its
    health: OK, then WARN after ``warn_after`` and ERROR after ``error_after`` seconds (of wall
    time: a stalled stack has no sim time).

    ``wait(what, since)`` while it waits (``what`` names the inputs, ``since`` is when the wait
    began), ``done(now)`` once the tick is answered. ``status(now)`` is (level, "stalled: waiting
    for <what>") once the wait is past ``warn_after`` (run_stack.py shows that message), else
    None. ``stalls`` counts the waits that went past it and ``stalled_s`` their total length."""

    def __init__(self, warn_after: float = 2.0, error_after: float = 30.0):
        self.warn_after, self.error_after = float(warn_after), float(error_after)
        self.since: float | None = None
        self.what = ""
        self.stalls, self.stalled_s = 0, 0.0

    def wait(self, what: str, since: float) -> None:
        if self.since is None:
            self.since = since
        self.what = what

    def done(self, now: float) -> None:
        if self.since is not None and now - self.since >= self.warn_after:
            self.stalls += 1
            self.stalled_s += now - self.since
        self.since = None

    def waited(self, now: float) -> float:
        return 0.0 if self.since is None else now - self.since

    def status(self, now: float):
        waited = self.waited(now)
        if self.since is None or waited < self.warn_after:
            return None
        return (ERROR_LEVEL if waited >= self.error_after else WARN_LEVEL), f"stalled: waiting for {self.what}"

    def counters(self, now: float) -> dict:
        """For /diagnostics: the stalls so far (the one going on included) and their seconds."""
        going = self.status(now) is not None
        return {"stalls": self.stalls + going,
                "stalled_s": round(self.stalled_s + (self.waited(now) if going else 0.0), 1)}
