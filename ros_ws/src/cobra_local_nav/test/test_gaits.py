import numpy as np
import pytest

from cobra_local_nav.cpg import action_bounds, split_action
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


def test_an_axial_gait_is_steered_along_the_body_axis():
    """Tumbling moves along the body axis (gaits.yaml ``travel: axial``): the steering learns
    which omega sign moves the body forward, and sends it toward the goal's end of the axis."""
    from cobra_local_nav.policy_registry import SteeredPreset
    assert get_gait("tumbling").travel == "axial" and get_gait("sidewinding").travel == "lateral"
    steer = SteeredPreset("tumbling")
    first = steer.act(0.0, 0.0, 0.0, 5.0, 0.0)             # goal ahead, on the axis
    sign = float(first.omega[0])
    steer.act(-0.2, 0.0, 0.0, 5.0, 0.0)                     # ... but that sign moved the body backward
    assert steer.act(-0.2, 0.0, 0.0, 5.0, 0.0).omega[0] == -sign    # so the other sign goes forward
    assert steer.act(-0.2, 0.0, 0.0, -5.0, 0.0).omega[0] == sign    # and this one goes toward a goal behind
    side = SteeredPreset("sidewinding")                  # a lateral gait: the goal's side decides
    assert side.act(0.0, 0.0, 0.0, 0.0, 5.0).omega[0] == -side.act(0.0, 0.0, 0.0, 0.0, -5.0).omega[0]
