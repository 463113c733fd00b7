"""What run_stack.py watches besides the robot (plain Python, fed by its observer node):

- ``StallMeter``: the stack's health from /diagnostics. A lockstep node that has waited past
  its ``lockstep_warn_after`` for a tick's inputs says "stalled: waiting for X"
  (cobra_common.tick_sync.StallClock); the progress line shows that instead of a sinking
  real-time factor, and summary.json counts the stalls and their wall time.
- ``GoalGate``: when run_stack sends its own goal. In lockstep the stack rests at t = 0 until
  the goal comes, so the goal waits until the stack is ready (the observer sees /odom, the
  planner listens) and every subscription of the observer (the trajectory's, the bag's) has a
  publisher matched, so that the trajectory and the bag start at t = 0; past ``listen_wait``
  wall seconds it goes on anyway, once naming what it misses. It is sent again each
  ``resend`` s while the planner still says it waits (a first goal can be lost to discovery).
- ``GoalBook``: the goals of a serve-mode run (``run_stack.py --serve``), taken from /goal_pose
  whoever sent them, each closed by the planner's /navigation/status ("goal reached", a
  failure), by the next goal, or refused at once when malformed, as the planner refuses it.
  Each closed goal is a line of goals.jsonl in the run folder.
"""

from __future__ import annotations

import collections
import json
import math
from pathlib import Path

import numpy as np

def choose_goal(world, which, start_xy=None) -> tuple[float, float]:
    """'near': the closest free block at least 4 blocks of path away from the start (default:
    the world's); 'far': the farthest one."""
    from cobra_planner.grid_astar import astar
    if not isinstance(which, str):
        return which
    start = world.block_of(*(start_xy or world.default_start()))
    free = world.blocks == 0
    # Breadth-first distances over the 4-connected free blocks (what the cave's flood fill keeps).
    dist = {start: 0}
    queue = collections.deque([start])
    while queue:
        r, c = queue.popleft()
        for nr, nc in ((r + 1, c), (r - 1, c), (r, c + 1), (r, c - 1)):
            if 0 <= nr < free.shape[0] and 0 <= nc < free.shape[1] and free[nr, nc] and (nr, nc) not in dist:
                dist[(nr, nc)] = dist[(r, c)] + 1
                queue.append((nr, nc))
    cells = sorted(dist, key=lambda cell: (dist[cell], cell))
    cell = next(c for c in cells if dist[c] >= 4) if which == "near" else cells[-1]
    astar(np.where(free, 1.0, np.inf), start, cell)      # reachable by the planner's moves too
    return world.block_center(*cell)


class GoalGate:
    """The goal-sending schedule of StackRun.follow behind one ``update()``."""

    def __init__(self, start: float, listen_wait: float = 30.0, settle: float = 0.5, resend: float = 1.0):
        if not (listen_wait >= 0.0 and settle >= 0.0 and resend > 0.0):
            raise ValueError(f"GoalGate: listen_wait {listen_wait}, settle {settle} >= 0 and resend {resend} > 0 expected")
        self.start, self.listen_wait, self.settle, self.resend = start, listen_wait, settle, resend
        self.ready_since: float | None = None   # when the stack was first ready (wall s)
        self.last_sent = -math.inf
        self.warned = False

    def update(self, now: float, ready: bool, unheard: list[str], waiting: bool) -> tuple[bool, str | None]:
        """One spin of the observer at wall time ``now``: ``ready``, the stack can take a goal;
        ``unheard``, the observer's topics with no publisher matched yet; ``waiting``, there is a
        goal to send and the planner has none yet. Returns (send the goal now, a warning to
        print once)."""
        warning = None
        if ready and unheard:
            if now - self.start < self.listen_wait:
                ready = False
            elif not self.warned:
                self.warned = True
                warning = (f"no publisher matched yet on {', '.join(unheard)} after {self.listen_wait:.0f} s; "
                           "the run goes on, and their first messages may be missing from it")
        if ready and self.ready_since is None:
            self.ready_since = now
        send = (waiting and self.ready_since is not None and now - self.ready_since > self.settle
                and now - self.last_sent > self.resend)
        if send:
            self.last_sent = now
        return send, warning


STALLED = "stalled"
OK, WARN, ERROR = 0, 1, 2


class StallMeter:
    def __init__(self):
        self.nodes: dict[str, tuple[int, str]] = {}   # node -> (level, message), the newest
        self.since: float | None = None               # when the current stall began (wall s)
        self.count, self.total_s = 0, 0.0

    def update(self, node: str, level: int, message: str) -> None:
        self.nodes[node] = (int(level), message)

    def stalled(self) -> str | None:
        """'waiting for X (/node)' of the first node that says it is stalled, or None."""
        for node, (level, message) in sorted(self.nodes.items()):
            if level != OK and message.startswith(STALLED):
                return f"{message.split(': ', 1)[-1]} (/{node})"
        return None

    def tick(self, now: float, active: bool = True) -> str | None:
        """Account for the time up to ``now``; only an ``active`` stack's stalls count (the
        stack at rest before its first tick, while the nodes start, is not stalled)."""
        what = self.stalled() if active else None
        if what is not None and self.since is None:
            self.since, self.count = now, self.count + 1
        elif what is None and self.since is not None:
            self.total_s += now - self.since
            self.since = None
        return what

    def summary(self, now: float) -> dict:
        going = now - self.since if self.since is not None else 0.0
        return {"stalls": self.count, "stall_time_s": round(self.total_s + going, 1)}


def goal_problem(frame_id: str, values) -> str | None:
    """Why the planner refuses this /goal_pose (cobra_planner.planner_node), or None."""
    if frame_id != "map":
        return f"header.frame_id: expected 'map', got {frame_id!r}"
    if not all(math.isfinite(v) for v in values):
        return "the pose is not finite"
    return None


class GoalBook:
    TERMINAL = ("goal reached", "failed")
    EARLY_KEPT = 16                    # outcomes kept for goals not yet here (the oldest go first)

    def __init__(self, path: Path | None = None):
        self.path = Path(path) if path is not None else None
        self.closed: list[dict] = []
        self.current: dict | None = None
        self.previous: dict | None = None   # the goal a new one replaced, until its fate is known
        self.armed = False             # a status of the current goal's own has come
        self.last_terminal = None      # (level, message) of the last terminal status
        self.early: dict = {}          # (x, y) -> (level, message, sim time): outcomes that came before their goal

    def goal(self, x: float, y: float, frame_id: str, values, sim_time: float) -> None:
        """A /goal_pose came (``values``: the fields the planner checks for finiteness)."""
        entry = {"goal": [x, y], "sent_sim_time_s": round(sim_time, 3)}
        why = goal_problem(frame_id, values)
        if why is not None:
            self._close(dict(entry, outcome="refused", reason=why, sim_time_s=round(sim_time, 3)))
            return
        if self.current is not None and self.current["goal"] == [x, y]:
            return                     # the same goal again (sent until the planner listens)
        if (x, y) in self.early:
            # its outcome came first (two topics, either order): the goal is over as it arrives
            level, message, when = self.early.pop((x, y))
            self._replaced()
            if self.current is not None:
                self.previous = dict(self.current, replaced_sim_time_s=round(sim_time, 3))
                self.current = None
            self._outcome(entry, message, when)
            return
        self._replaced()
        if self.current is not None:
            # Its outcome may still be on its way (the planner's status and the next goal come on
            # two topics, in either order): the planner's next status tells.
            self.previous = dict(self.current, replaced_sim_time_s=round(sim_time, 3))
        self.current, self.armed = entry, False

    def status(self, level: int, message: str, sim_time: float, goal=None) -> dict | None:
        """The planner's /navigation/status, about ``goal`` (x, y) when it names one; the goal it
        closes, if it does."""
        if message.startswith("refused"):
            return None                # about a malformed goal (closed when it came), not the current one
        terminal = message == "goal reached" or (level == ERROR and not message.startswith("localization lost"))
        if goal is not None and self.previous is not None and list(goal) == self.previous["goal"] and (
                self.current is None or list(goal) != self.current["goal"]):
            if terminal:               # the replaced goal's own outcome, which came after the next goal
                prev, self.previous = self.previous, None
                prev.pop("replaced_sim_time_s")
                return self._outcome(prev, message, sim_time)
            return None
        if goal is not None and (self.current is None or list(goal) != self.current["goal"]):
            if terminal and not any(g["goal"] == list(goal) for g in self.closed[-3:]):
                self.early[tuple(goal)] = (level, message, sim_time)    # its goal may still be on its way
                while len(self.early) > self.EARLY_KEPT:
                    self.early.pop(next(iter(self.early)))
            return None                # about a goal that is over, or not yet here
        self._replaced()       # the planner is on the current goal: the one before was replaced
        if not terminal:
            self.armed = self.armed or self.current is not None
            return None
        key = (int(level), message)
        if self.current is None or (not self.armed and key == self.last_terminal):
            self.last_terminal = key   # (the planner says its last outcome again once a second)
            return None
        self.last_terminal = key
        closed, self.current = self.current, None
        return self._outcome(closed, message, sim_time)

    def _outcome(self, entry: dict, message: str, sim_time: float) -> dict:
        closed = dict(entry, outcome="reached" if message == "goal reached" else "failed",
                      reason=message, sim_time_s=round(sim_time, 3))
        self._close(closed)
        return closed

    def _replaced(self) -> None:
        if self.previous is not None:
            prev, self.previous = self.previous, None
            when = prev.pop("replaced_sim_time_s")
            self._close(dict(prev, outcome="replaced", reason="a new goal came", sim_time_s=when))

    def finish(self) -> None:
        """At the end of a run: a replaced goal whose outcome never came was replaced."""
        self._replaced()

    def _close(self, entry: dict) -> None:
        self.closed.append(entry)
        if self.path is not None:
            with open(self.path, "a") as f:
                f.write(json.dumps(entry) + "\n")

    def summary(self) -> dict:
        self.finish()
        outcomes = [g["outcome"] for g in self.closed]
        return {"goals": len(self.closed) + (self.current is not None),
                **{k: outcomes.count(k) for k in ("reached", "failed", "refused", "replaced")},
                "current_goal": self.current}
