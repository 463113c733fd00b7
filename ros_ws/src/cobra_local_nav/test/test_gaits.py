import numpy as np
import pytest

from cobra_local_nav.cpg_env import action_bounds, split_action
from cobra_local_nav.gaits import gait_names, get_gait


def test_four_gaits_of_fig2():
    assert set(gait_names()) == {"sidewinding", "lateral_rolling", "helical_rolling", "tumbling"}


@pytest.mark.parametrize("name", ["sidewinding", "lateral_rolling", "helical_rolling", "tumbling"])
def test_presets_are_valid_actions(name):
    gait = get_gait(name)
    action = gait.action()
    low, high = action_bounds()
    assert action.shape == (43,) and np.all(action >= low) and np.all(action <= high)
    R, omega, theta, delta = split_action(action)
    assert R[0] == gait.R_yaw and R[1] == gait.R_pitch
    assert theta[0] == pytest.approx(gait.kappa - gait.psi) and theta[1] == pytest.approx(gait.kappa + gait.psi)


def test_unknown_gait():
    with pytest.raises(ValueError, match="unknown preset 'slither'"):
        get_gait("slither")
