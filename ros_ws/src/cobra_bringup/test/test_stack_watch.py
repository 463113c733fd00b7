"""run_stack.py's view of stalls and of a serve-mode run's goals (cobra_bringup.stack_watch)."""

import json
import math

import pytest

from cobra_bringup.stack_watch import ERROR, OK, WARN, GoalBook, GoalGate, StallMeter


def test_a_stall_is_what_a_node_says_and_it_is_counted_with_its_wall_time():
    meter = StallMeter()
    meter.update("cobra_sim", OK, "running")
    assert meter.tick(0.0) is None
    meter.update("cobra_sim", WARN, "stalled: waiting for /joint_commands stamped t=1.00 s")
    assert meter.tick(1.0, active=False) is None                      # the stack at rest before its first tick
    assert meter.tick(2.0) == "waiting for /joint_commands stamped t=1.00 s (/cobra_sim)"
    meter.update("cobra_sim", ERROR, "stalled: waiting for /joint_commands stamped t=1.00 s")
    assert meter.tick(5.0) is not None
    assert meter.summary(6.0) == {"stalls": 1, "stall_time_s": 4.0}    # the one going on counts too
    meter.update("cobra_sim", OK, "running")
    meter.tick(7.0)
    meter.update("local_nav", WARN, "holding the posture: no fresh /odom")   # a WARN that is no stall
    assert meter.tick(8.0) is None and meter.summary(9.0) == {"stalls": 1, "stall_time_s": 5.0}


def test_goals_close_on_their_outcome_the_next_goal_or_at_once_when_malformed(tmp_path):
    book = GoalBook(tmp_path / "goals.jsonl")
    assert book.status(OK, "goal reached", 0.0) is None                # no goal yet
    book.goal(10.0, 5.0, "map", (10.0, 5.0, 0.0, 1.0), 1.0)
    book.goal(10.0, 5.0, "map", (10.0, 5.0, 0.0, 1.0), 1.1)            # the same goal again: no new one
    assert book.status(OK, "goal reached", 1.2) is None                 # the last outcome, said again
    assert book.status(OK, "following 1/3", 2.0) is None
    closed = book.status(OK, "goal reached", 30.0)
    assert closed["outcome"] == "reached" and closed["goal"] == [10.0, 5.0] and closed["sim_time_s"] == 30.0
    book.goal(math.nan, 5.0, "map", (math.nan, 5.0, 0.0, 1.0), 31.0)   # refused; no goal starts
    book.goal(1.0, 1.0, "odom", (1.0, 1.0, 0.0, 1.0), 31.0)
    assert book.current is None
    book.goal(99.0, 99.0, "map", (99.0, 99.0, 0.0, 1.0), 32.0)         # in a wall: the planner fails it
    assert book.status(WARN, "refused a goal (...)", 32.0) is None
    assert book.status(ERROR, "localization lost: no /odom for 2 s", 32.0) is None   # not an outcome
    assert book.status(ERROR, "failed: the goal cell (20, 20) is lethal", 32.1)["outcome"] == "failed"
    book.goal(3.0, 3.0, "map", (3.0, 3.0, 0.0, 1.0), 33.0)
    book.goal(4.0, 4.0, "map", (4.0, 4.0, 0.0, 1.0), 34.0)             # replaces the one before
    assert book.status(OK, "planning: 3 waypoints", 34.1, goal=(4.0, 4.0)) is None   # the planner is on it
    lines = [json.loads(line) for line in (tmp_path / "goals.jsonl").read_text().splitlines()]
    assert [g["outcome"] for g in lines] == ["reached", "refused", "refused", "failed", "replaced"]
    assert "not finite" in lines[1]["reason"] and "frame_id" in lines[2]["reason"]
    assert book.summary() == {"goals": 6, "reached": 1, "failed": 1, "refused": 2, "replaced": 1,
                              "current_goal": {"goal": [4.0, 4.0], "sent_sim_time_s": 34.0}}


def test_a_goals_outcome_that_comes_after_the_next_goal_is_its_own(tmp_path):
    """The planner fails a goal, and the next goal reaches run_stack's observer before that
    status does (two topics: either order). The planner names the goal each status is about."""
    book = GoalBook(tmp_path / "goals.jsonl")
    book.goal(1e4, -1e4, "map", (1e4, -1e4, 0.0, 1.0), 10.0)                  # off the map
    book.goal(5.0, 5.0, "map", (5.0, 5.0, 0.0, 1.0), 10.5)                    # the next goal, first
    failed = book.status(ERROR, "failed: goal cell (-1, 310) is outside the map", 10.6, goal=(1e4, -1e4))
    assert failed["outcome"] == "failed" and failed["goal"] == [1e4, -1e4]
    assert book.status(ERROR, "failed: goal cell (-1, 310) is outside the map", 11.6, goal=(1e4, -1e4)) is None
    assert book.current["goal"] == [5.0, 5.0]                                 # said again: still the next goal's
    assert book.status(OK, "planning: 4 waypoints", 11.7, goal=(5.0, 5.0)) is None
    assert book.status(OK, "goal reached", 40.0, goal=(5.0, 5.0))["outcome"] == "reached"
    book.goal(6.0, 6.0, "map", (6.0, 6.0, 0.0, 1.0), 41.0)
    book.goal(7.0, 7.0, "map", (7.0, 7.0, 0.0, 1.0), 42.0)                    # 6, 6 never heard of again
    assert book.summary()["replaced"] == 1
    lines = [json.loads(line) for line in (tmp_path / "goals.jsonl").read_text().splitlines()]
    assert [(g["goal"], g["outcome"]) for g in lines] == [([1e4, -1e4], "failed"), ([5.0, 5.0], "reached"),
                                                         ([6.0, 6.0], "replaced")]
    assert lines[2]["sim_time_s"] == 42.0


def test_a_goals_outcome_that_comes_before_the_goal_itself_is_its_own(tmp_path):
    """The planner fails a goal at once, and its status reaches run_stack's observer before the
    /goal_pose does (seen on a loaded machine): the goal closes as it arrives, and the next
    one is followed."""
    book = GoalBook(tmp_path / "goals.jsonl")
    book.goal(5.0, 5.0, "map", (5.0, 5.0, 0.0, 1.0), 1.0)
    assert book.status(OK, "goal reached", 9.0, goal=(5.0, 5.0))["outcome"] == "reached"
    assert book.status(OK, "goal reached", 10.0, goal=(5.0, 5.0)) is None           # said again
    assert book.status(ERROR, "failed: goal cell (-1, 310) is outside the map", 10.2, goal=(1e4, -1e4)) is None
    book.goal(1e4, -1e4, "map", (1e4, -1e4, 0.0, 1.0), 10.1)                         # its goal, after it
    assert book.current is None
    book.goal(6.0, 6.0, "map", (6.0, 6.0, 0.0, 1.0), 11.0)
    assert book.status(OK, "planning: 3 waypoints", 11.1, goal=(6.0, 6.0)) is None
    book.goal(5.0, 5.0, "map", (5.0, 5.0, 0.0, 1.0), 12.0)                           # an old goal again
    assert book.current["goal"] == [5.0, 5.0]                   # a repeat of its old outcome does not close it
    assert book.status(OK, "goal reached", 12.5, goal=(5.0, 5.0)) is None and book.current is not None
    book.summary()
    lines = [json.loads(line) for line in (tmp_path / "goals.jsonl").read_text().splitlines()]
    assert [(g["goal"], g["outcome"]) for g in lines] == [([5.0, 5.0], "reached"), ([1e4, -1e4], "failed"),
                                                         ([6.0, 6.0], "replaced")]


def test_outcomes_of_several_goals_that_come_before_them_are_each_kept_for_their_own_goal(tmp_path):
    """Two goals sent back to back, both failed at once, both statuses ahead of both goals:
    each goal closes with its own outcome as it arrives."""
    book = GoalBook(tmp_path / "goals.jsonl")
    assert book.status(ERROR, "failed: goal cell (-1, 310) is outside the map", 1.0, goal=(1e4, -1e4)) is None
    assert book.status(ERROR, "failed: the goal cell (20, 20) is lethal", 1.1, goal=(99.0, 99.0)) is None
    book.goal(1e4, -1e4, "map", (1e4, -1e4, 0.0, 1.0), 1.2)
    book.goal(99.0, 99.0, "map", (99.0, 99.0, 0.0, 1.0), 1.3)
    assert book.current is None
    assert [(g["goal"], g["reason"]) for g in book.closed] == [
        ([1e4, -1e4], "failed: goal cell (-1, 310) is outside the map"), ([99.0, 99.0], "failed: the goal cell (20, 20) is lethal")]
    for k in range(GoalBook.EARLY_KEPT + 5):          # a flood of outcomes for goals that never come is bounded
        book.status(ERROR, "failed: lethal", 2.0 + k, goal=(float(k), 0.0))
    assert len(book.early) == GoalBook.EARLY_KEPT and (0.0, 0.0) not in book.early


def test_the_goal_waits_for_a_ready_stack_and_its_listeners_then_is_sent_again_while_the_planner_waits():
    gate = GoalGate(start=100.0, listen_wait=30.0, settle=0.5, resend=1.0)
    assert gate.update(100.0, False, [], True) == (False, None)          # no /odom yet
    assert gate.update(101.0, True, ["/tactile"], True) == (False, None)  # a tap has no publisher yet
    assert gate.update(102.0, True, [], True) == (False, None)           # ready now: it settles first
    assert gate.update(102.4, True, [], True) == (False, None)
    assert gate.update(102.6, True, [], True) == (True, None)            # sent
    assert gate.update(103.0, True, [], True) == (False, None)           # not again within a second
    assert gate.update(103.7, True, [], True) == (True, None)            # the planner still waits: again
    assert gate.update(105.0, True, [], False) == (False, None)          # it took the goal
    assert gate.update(106.0, False, [], True)[0]                        # readiness, once seen, is kept


def test_past_the_listen_wait_the_goal_goes_anyway_and_what_it_misses_is_named_once():
    gate = GoalGate(start=0.0, listen_wait=30.0, settle=0.5, resend=1.0)
    assert gate.update(29.0, True, ["/tactile", "/odom"], True) == (False, None)
    send, warning = gate.update(30.0, True, ["/tactile", "/odom"], True)
    assert not send and "/tactile, /odom" in warning and "30 s" in warning
    assert gate.update(30.6, True, ["/tactile"], True) == (True, None)   # the warning is not said again
    assert gate.update(40.0, True, ["/tactile"], False) == (False, None)  # serve mode: no goal of its own
    with pytest.raises(ValueError, match="resend"):
        GoalGate(start=0.0, resend=0.0)
