"""Cross-package and end-to-end tests. Each run keeps ROS traffic on loopback and in a domain of its own."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
os.environ.setdefault("ROS_DOMAIN_ID", str(150 + os.getpid() % 80))
os.environ["RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"] = "0"


@pytest.fixture
def flat_world():
    from cobra_sim.worlds import World
    return World(name="flat", description="flat test ground", heights=np.zeros((121, 121)),
                 cell=0.1, origin=(-6.0, -6.0), friction=1.0, seed=0)


def changes(rows: dict, times, column: int) -> list:
    """A trajectory.csv column's values over ``times`` (``rows``: sim time -> row), each once, in
    the order they came. The observer writes into each /odom row the newest /waypoint, status and
    gait selection it has taken; the planner answers /odom at t with /waypoint at t within a
    millisecond, on another topic, so which of the two it takes first is chance (test_flood), and
    a row may show a value one row early or late: the sequence of values is what repeats."""
    values = [rows[t][column] for t in times if rows[t][column] not in ("", "nan")]
    return [v for k, v in enumerate(values) if k == 0 or v != values[k - 1]]


def run_script(name, *args, timeout=600):
    """Run scripts/<name> the way a user would; returns the CompletedProcess."""
    return subprocess.run([sys.executable, str(ROOT / "scripts" / name), *map(str, args)],
                          capture_output=True, text=True, timeout=timeout, cwd=ROOT)
