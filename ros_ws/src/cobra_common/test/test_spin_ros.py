import pytest
import rclpy
from rclpy.executors import SingleThreadedExecutor

import time

from cobra_common.spin_ros import executor_kind, make_executor, spin


@pytest.fixture
def context():
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    yield ctx
    rclpy.shutdown(context=ctx)


def test_events_executor_is_the_default(monkeypatch, context):
    monkeypatch.delenv("COBRA_EXECUTOR", raising=False)
    assert executor_kind() == "events"
    assert type(make_executor("events", context)).__name__ == "EventsExecutor"     # a pybind11 class
    assert isinstance(make_executor("single", context), SingleThreadedExecutor)


def test_unknown_executor_is_refused_by_name(monkeypatch):
    monkeypatch.setenv("COBRA_EXECUTOR", "multi")
    with pytest.raises(ValueError, match="COBRA_EXECUTOR.*'multi'"):
        executor_kind()


class _Stuck:
    """An executor whose third spin_once does not come back for a while (a hang)."""

    def __init__(self):
        self.calls = 0

    def spin_once(self, timeout_sec):
        self.calls += 1
        time.sleep(1.5 if self.calls == 3 else 0.01)


def test_a_spin_once_that_hangs_dumps_every_threads_traceback_and_a_live_loop_does_not(capfd):
    stuck = _Stuck()
    spin(stuck, "events", hang_dump_s=0.5, ok=lambda: stuck.calls < 5)
    err = capfd.readouterr().err
    assert "Timeout (0:00:00.500000)!" in err and "spin_once" in err     # where it hung, in the dump
    live = _Stuck()
    live.calls = 3                              # past the slow call: every spin_once comes back at once
    spin(live, "events", hang_dump_s=0.5, ok=lambda: live.calls < 60)
    assert "Timeout" not in capfd.readouterr().err
