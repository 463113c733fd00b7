"""Different gaits light different taxels (paper Fig. 2): rolling sweeps the contact around
each ring, sidewinding keeps it on one side and lifts whole links off the ground."""

import numpy as np

from cobra_local_nav.open_loop import GaitRunner
from cobra_sim.core import CobraSim


def pattern(world, gait):
    sim = CobraSim(world)
    log = GaitRunner(sim, gait).run(6.0).arrays()
    tactile = log["tactile"][100:]                  # after 2 s
    lay = sim.layout
    per_angle = np.array([tactile[:, (lay.angle == a)].sum() for a in np.unique(lay.angle)])
    angle_share = per_angle / per_angle.sum()
    per_link = np.array([(tactile[:, lay.link == i].sum(axis=1) > 1.0).mean() for i in range(12)])
    return angle_share, per_link, tactile


def entropy(p):
    p = p[p > 0]
    return float(-(p * np.log(p)).sum())


def test_rolling_and_sidewinding_patterns_differ(flat_world):
    roll_angle, roll_links, roll = pattern(flat_world, "lateral_rolling")
    side_angle, side_links, side = pattern(flat_world, "sidewinding")
    # Rolling: contact visits every angle of the ring almost evenly.
    assert entropy(roll_angle) > 0.9 * np.log(9)
    # Sidewinding: links are in contact only part of the time (they are lifted and set down).
    assert side_links.mean() < 0.8 * roll_links.mean()
    # And the time-averaged images are far apart.
    a, b = roll.mean(axis=0), side.mean(axis=0)
    cos = a @ b / (np.linalg.norm(a) * np.linalg.norm(b))
    assert cos < 0.9
