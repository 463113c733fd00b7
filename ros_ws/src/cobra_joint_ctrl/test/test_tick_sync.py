from types import SimpleNamespace

from cobra_joint_ctrl.tick_sync import StampBuffer, split_ns, stamp_ns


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
