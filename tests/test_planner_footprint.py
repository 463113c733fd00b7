"""The planner's inflation radii come from the robot: measured here, over the four scripted
gaits on flat ground, against config/planner.yaml (README "Planner")."""

import numpy as np
import pytest
import yaml

from conftest import ROOT

GAITS = ["sidewinding", "lateral_rolling", "helical_rolling", "tumbling"]


def body_extent(world, gait, ticks=800):
    """Largest distance of a link centre sideways of the body's principal axis, and from the CoM."""
    from cobra_local_nav.open_loop import GaitRunner
    from cobra_sim.core import CobraSim
    sim = CobraSim(world)
    sim.reset()
    runner = GaitRunner(sim, gait)
    side = reach = 0.0
    for k in range(ticks):
        runner.tick()
        if k > 100 and k % 10 == 0:
            q = sim.link_positions()[:, :2]
            q = q - q.mean(axis=0)
            _, axes = np.linalg.eigh(q.T @ q)
            side = max(side, float(np.abs(q @ axes[:, 0]).max()))
            reach = max(reach, float(np.hypot(*q.T).max()))
    return side, reach


def test_inflation_covers_the_body_in_every_gait(flat_world):
    from cobra_sim.params import load_robot_params
    path = ROOT / "ros_ws/src/cobra_planner/config/planner.yaml"
    cfg = yaml.safe_load(path.read_text())["planner"]["ros__parameters"]
    radius = load_robot_params().robot["link_radius"]
    extents = [body_extent(flat_world, g) for g in GAITS]
    side, reach = max(e[0] for e in extents), max(e[1] for e in extents)
    assert cfg["robot_half_width"] >= side + radius
    assert cfg["inflation_radius"] >= reach + radius
    # and not wastefully more (narrow passages stay open): within 10 cm of the measurement
    assert cfg["robot_half_width"] == pytest.approx(side + radius, abs=0.1)
    assert cfg["inflation_radius"] == pytest.approx(reach + radius, abs=0.1)
