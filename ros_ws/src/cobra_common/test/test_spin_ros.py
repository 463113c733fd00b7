import pytest
import rclpy
from rclpy.executors import SingleThreadedExecutor

from cobra_common.spin_ros import executor_kind, make_executor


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
