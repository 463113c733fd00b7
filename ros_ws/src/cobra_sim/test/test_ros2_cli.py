"""The ros2 CLI subset's service calls: a node that is not there, one that answers, and one that
is there but does not answer in time (each told apart; no ROS graph needed)."""

import pytest

from cobra_sim import ros2_cli


class Future:
    def __init__(self, result=None, done=False):
        self._result, self._done = result, done

    def done(self):
        return self._done

    def result(self):
        return self._result


class Client:
    def __init__(self, available, future):
        self.available, self.future = available, future

    def wait_for_service(self, timeout_sec):
        return self.available

    def call_async(self, request):
        return self.future


class Cli:
    def __init__(self, client):
        self.client = client

    def create_client(self, srv_type, name):
        return self.client


@pytest.fixture(autouse=True)
def no_spin(monkeypatch):
    monkeypatch.setattr(ros2_cli.rclpy, "spin_once", lambda node, timeout_sec=None: None)


def test_a_node_that_is_not_there_gives_none():
    assert ros2_cli.call(Cli(Client(False, Future())), object, "/x/get_parameters", None, timeout=0.1) is None


def test_an_answer_is_returned():
    answer = object()
    assert ros2_cli.call(Cli(Client(True, Future(answer, done=True))), object, "/x/get_parameters", None,
                         timeout=0.1) is answer


def test_a_node_that_does_not_answer_in_time_is_told_apart():
    with pytest.raises(ros2_cli.NoAnswer, match="/x/get_parameters is there but did not answer"):
        ros2_cli.call(Cli(Client(True, Future())), object, "/x/get_parameters", None, timeout=0.1)
