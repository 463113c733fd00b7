import math

import numpy as np

from cobra_planner.costmap import LETHAL, Costmap
from cobra_planner.waypoints import Route, cut, distance_to_polyline, line_of_sight, shortcut, with_headings


def test_cut_keeps_one_point_per_spacing_and_the_goal():
    pts = np.column_stack([np.arange(0, 20.5, 0.5), np.zeros(41)])     # 20 m straight, 0.5 m steps
    idx = cut(pts, 4.0)
    assert np.allclose(pts[idx, 0], [4, 8, 12, 16, 20])
    assert cut(pts[:3], 4.0).tolist() == [2]                            # shorter than a block: the goal


def test_line_of_sight_and_shortcut_stay_off_lethal_cells():
    cost = np.zeros((20, 20), np.int16)
    cost[5:20, 10] = LETHAL                                  # a wall with a gap at the top rows 0..4
    cm = Costmap(1.0, (0.0, 0.0), cost)
    assert line_of_sight(cm, (2.5, 2.5), (15.5, 2.5), 60)
    assert not line_of_sight(cm, (2.5, 10.5), (15.5, 10.5), 60)
    pts = np.array([[5.5, 2.5], [9.5, 2.5], [13.5, 2.5], [15.5, 6.5], [15.5, 10.5]])
    keep = shortcut((2.5, 10.5), pts, cm, 60, max_spacing=100.0)
    kept = pts[keep]
    anchors = np.vstack([[2.5, 10.5], kept])
    assert all(line_of_sight(cm, a, b, 60) for a, b in zip(anchors[:-1], anchors[1:]))
    assert len(kept) < len(pts) and np.array_equal(kept[-1], pts[-1])
    assert (np.hypot(*np.diff(anchors, axis=0).T) <= 100.0).all()
    short = shortcut((2.5, 10.5), pts, cm, 60, max_spacing=4.5)
    assert len(short) == len(pts)                            # nothing may be skipped that far


def test_headings_point_along_the_path_and_the_goal_keeps_its_yaw():
    wp = with_headings(np.array([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]), (0.0, 0.0), 0.3)
    assert np.allclose(wp[:, 2], [math.pi / 2, math.pi, 0.3])


def test_route_advances_and_measures_deviation():
    path = np.column_stack([np.linspace(0, 12, 25), np.zeros(25)])
    wps = with_headings(np.array([[4.0, 0.0], [8.0, 0.0], [12.0, 0.0]]), (0, 0), 0.0)
    route = Route(wps, path, tolerance=1.0, goal_tolerance=0.5)
    assert not route.update(3.2, 0.0) and route.index == 1 and route.passed == [(4.0, 0.0)]
    assert route.deviation(5.0, 2.0) == 2.0
    assert route.distance_left(7.0, 0.0) == 5.0
    assert route.update(7.5, 0.0) is False and route.index == 2
    assert route.update(11.8, 0.1) is True and route.reached


def test_a_robot_carried_past_a_waypoint_goes_on_to_the_next_but_the_goal_needs_its_tolerance():
    """With pass_beyond, a robot 1.5 m beside the path (outside the 1 m tolerance) advances once
    the path point nearest to it lies past the waypoint, not before; the goal is reached only
    within its own tolerance. On a cave floor with descents a robot slid past its waypoint and turned back
    uphill to it for good (results/cave_patches/README.md)."""
    path = np.column_stack([np.linspace(0, 12, 25), np.zeros(25)])
    wps = with_headings(np.array([[4.0, 0.0], [8.0, 0.0], [12.0, 0.0]]), (0, 0), 0.0)
    plain = Route(wps, path, tolerance=1.0, goal_tolerance=0.5)
    assert not plain.update(4.6, 1.5) and plain.index == 0          # without pass_beyond: tolerance only
    route = Route(wps, path, tolerance=1.0, goal_tolerance=0.5, pass_beyond=True)
    assert not route.update(3.8, 1.5) and route.index == 0          # beside it, not past it
    assert not route.update(4.0, 1.5) and route.index == 0          # level with it
    assert not route.update(4.6, 1.5) and route.index == 1 and route.passed == [(4.0, 0.0)]
    assert not route.update(13.0, 1.5) and route.index == 2 and not route.reached   # past the goal: not reached
    assert route.update(12.2, 0.2) and route.reached
    # a path that turns: a robot that cuts the corner goes on to the waypoint after it
    path = np.vstack([np.column_stack([np.linspace(0, 4, 9), np.zeros(9)]),
                      np.column_stack([np.full(8, 4.0), np.linspace(0.5, 4, 8)])])
    route = Route(with_headings(np.array([[4.0, 0.0], [4.0, 4.0]]), (0, 0), 0.0), path, 1.0, 0.5, True)
    assert not route.update(3.2, 1.5) and route.index == 1


def test_distance_to_polyline():
    poly = np.array([[0.0, 0.0], [4.0, 0.0], [4.0, 4.0]])
    assert distance_to_polyline((2.0, 1.0), poly) == 1.0
    assert distance_to_polyline((6.0, 2.0), poly) == 2.0
    assert distance_to_polyline((-3.0, -4.0), poly) == 5.0
