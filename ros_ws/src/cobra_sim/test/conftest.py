import numpy as np
import pytest

from cobra_sim.worlds import World


@pytest.fixture
def flat_world():
    """A perfectly flat 8 m x 8 m world (no slope, so a straight robot stays at rest)."""
    return World(name="flat", description="flat test ground", heights=np.zeros((81, 81)),
                 cell=0.1, origin=(-4.0, -4.0), friction=1.0, seed=0)
