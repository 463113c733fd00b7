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


def run_script(name, *args, timeout=600):
    """Run scripts/<name> the way a user would; returns the CompletedProcess."""
    return subprocess.run([sys.executable, str(ROOT / "scripts" / name), *map(str, args)],
                          capture_output=True, text=True, timeout=timeout, cwd=ROOT)
