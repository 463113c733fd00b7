from types import SimpleNamespace

from cobra_common.tick_sync import ERROR_LEVEL, WARN_LEVEL, AnswerCache, StallClock, StampBuffer, split_ns, stamp_ns


def test_stamps_round_trip_between_time_and_nanoseconds():
    ns = 12 * 1_000_000_000 + 345
    sec, nanosec = split_ns(ns)
    assert (sec, nanosec) == (12, 345)
    assert stamp_ns(SimpleNamespace(sec=sec, nanosec=nanosec)) == ns


def test_the_buffer_keeps_the_newest_depth_stamps_and_finds_them_in_order():
    buf = StampBuffer(["states", "targets"], depth=3)
    for ns in (40, 10, 30, 20):                       # out of order: the oldest (10) goes
        buf.put("states", ns, f"s{ns}")
    assert buf.stamps("states") == [20, 30, 40]
    assert buf.get("states", 10) is None and buf.get("states", 30) == "s30"
    assert buf.latest("states") == (40, "s40") and buf.latest("targets") == (None, None)
    assert buf.stamps("states", after=20) == [30, 40]
    assert buf.stamps("states", after=20, upto=30) == [30]
    assert buf.stamps("states", upto=25) == [20] and buf.stamps("targets", after=0) == []
    buf.drop_before(30)
    assert buf.stamps("states") == [30, 40]
    buf.put("states", 40, "another s40")              # the same stamp again: the first one stays
    assert buf.get("states", 40) == "s40"


def test_the_answer_cache_keeps_the_last_answers_and_gives_those_up_to_a_stamp():
    cache = AnswerCache(depth=3)
    for ns in (10, 20, 30, 40):
        cache.put(ns, f"answer {ns}")
    assert cache.get(10) is None and cache.get(40) == "answer 40"          # only the last 3 are kept
    assert cache.upto(30, 2) == ["answer 20", "answer 30"]                  # oldest first
    assert cache.upto(40, 5) == ["answer 20", "answer 30", "answer 40"]
    assert cache.upto(15, 2) == []
    cache.clear()
    assert cache.get(40) is None


def test_a_wait_is_a_stall_past_warn_after_and_an_error_past_error_after():
    clock = StallClock(warn_after=2.0, error_after=10.0)
    assert clock.status(100.0) is None and clock.counters(100.0) == {"stalls": 0, "stalled_s": 0.0}
    clock.wait("/joint_commands stamped t=1.00 s", since=100.0)
    clock.wait("/joint_commands stamped t=1.00 s", since=101.0)             # the first since stays
    assert clock.status(101.9) is None                                     # a short wait is no stall
    assert clock.status(102.5) == (WARN_LEVEL, "stalled: waiting for /joint_commands stamped t=1.00 s")
    assert clock.counters(103.0) == {"stalls": 1, "stalled_s": 3.0}
    assert clock.status(111.0)[0] == ERROR_LEVEL
    clock.done(112.0)
    assert clock.status(112.0) is None and clock.counters(200.0) == {"stalls": 1, "stalled_s": 12.0}
    clock.wait("x", since=300.0)
    clock.done(301.0)                                                      # under warn_after: not counted
    assert clock.counters(400.0) == {"stalls": 1, "stalled_s": 12.0}


def test_a_joint_answer_is_stamped_named_and_carries_one_field():
    import pytest
    from cobra_common.contract import JOINT_NAMES
    from cobra_common.joint_msgs import joint_answer
    msg = joint_answer(1_250_000_000, "effort", range(11))
    assert (msg.header.stamp.sec, msg.header.stamp.nanosec) == (1, 250_000_000)
    assert list(msg.name) == JOINT_NAMES and list(msg.effort) == [float(k) for k in range(11)]
    assert len(msg.position) == 0 and len(msg.velocity) == 0
    with pytest.raises(ValueError, match="field"):
        joint_answer(0, "velocity", range(11))
