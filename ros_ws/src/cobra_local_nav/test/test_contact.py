"""cobra_local_nav.contact: the resultant contact force on each link, from the taxels' forces
and positions alone, and its tilt; and the same reading in CobraAdaptive-v0 and the skin switch."""

import numpy as np
import pytest

from cobra_local_nav.contact import LinkForces, tilt_deg
from cobra_sim.tactile import TaxelLayout


def ring_world(layout, tilt_deg_about_x=0.0):
    """Taxel positions of a straight body along x, rolled by nothing and lying on a plane tilted
    about the body's axis: the body frame's z is the plane's normal."""
    local = layout.local_positions()
    s = np.array([i * 1.7 / 12 for i in layout.link])
    a = np.radians(tilt_deg_about_x)
    rot = np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])
    return (local + np.c_[s, np.zeros((len(s), 2))]) @ rot.T, rot


@pytest.mark.parametrize("slope", [0.0, 20.0])
def test_a_link_pressed_from_below_feels_the_plane_normal(slope):
    layout = TaxelLayout.build(207, 9, 12, 1.7, 0.05)
    positions, rot = ring_world(layout, slope)
    forces = np.zeros(207)
    bottom = np.flatnonzero((layout.link == 3) & np.isclose(layout.angle, 2 * np.pi * 7 / 9))   # angle 280 deg: underneath
    near = np.flatnonzero((layout.link == 3) & np.isclose(layout.angle, 2 * np.pi * 6 / 9))
    forces[bottom], forces[near] = 10.0, 2.0
    out = LinkForces(layout.ring, layout.link)(positions, forces)
    assert out.shape == (12, 3)
    assert np.abs(np.delete(out, 3, axis=0)).max() == 0.0                      # no other link felt anything
    # the resultant of the pushes toward the axis, 20 N at 280 deg and 4 N at 240 deg (two rings)
    want = -(20.0 * np.array([0, np.cos(np.radians(280)), np.sin(np.radians(280))])
             + 4.0 * np.array([0, np.cos(np.radians(240)), np.sin(np.radians(240))]))
    np.testing.assert_allclose(out[3], rot @ want, atol=1e-9)
    lean = np.degrees(np.arctan2(-want[1], want[2]))                            # 3.6 deg toward -y: off the bottom
    assert lean == pytest.approx(3.6, abs=0.1)                                  # and the plane leans that way too
    assert float(tilt_deg(out[3])) == pytest.approx(slope + lean, abs=1e-6)


def test_tilt_is_zero_without_force_and_bad_shapes_are_refused():
    assert float(tilt_deg(np.zeros(3))) == 0.0
    assert float(tilt_deg([0.0, 1.0, 1.0])) == pytest.approx(45.0)
    layout = TaxelLayout.build(207, 9, 12, 1.7, 0.05)
    with pytest.raises(ValueError, match="expected 207 taxels"):
        LinkForces(layout.ring, layout.link)(np.zeros((206, 3)), np.zeros(206))
    with pytest.raises(ValueError, match="ids alike"):
        LinkForces(layout.ring[:-1], layout.link)
