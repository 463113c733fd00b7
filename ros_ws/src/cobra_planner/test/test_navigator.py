import pytest
import numpy as np

from cobra_planner.costmap import LETHAL, Costmap
from cobra_planner.grid_astar import PlanError
from cobra_planner.navigator import ERROR, OK, WARN, NavConfig, Navigator


def corridor_map():
    """40 m x 20 m at 0.5 m: walls all round, a wall across x = 20 m with a gap at the top."""
    cost = np.zeros((40, 80), np.int16)
    cost[0, :] = cost[-1, :] = cost[:, 0] = cost[:, -1] = LETHAL
    cost[:30, 39:41] = LETHAL
    return Costmap(0.5, (0.0, 0.0), cost)


def make_nav(**kw):
    nav = Navigator(NavConfig(**kw))
    nav.set_map(corridor_map())
    nav.update(5.0, 5.0)
    return nav


def test_plan_goes_through_the_gap_with_waypoints_about_a_block_apart():
    nav = make_nav(shortcut=False)
    status = nav.set_goal(35.0, 5.0)
    assert status.level == OK and status.message.startswith("planning:")
    wps = nav.route.waypoints
    assert np.allclose(wps[-1, :2], (35.0, 5.0))
    assert wps[:, 1].max() > 15.0                         # through the gap at y > 15 m
    steps = np.hypot(*np.diff(np.vstack([[5.0, 5.0], wps[:, :2]]), axis=0).T)
    assert (steps <= 4.0 * np.sqrt(2) + 0.75).all() and (steps[:-1] >= 3.0).all()


def test_shortcut_keeps_fewer_waypoints_but_the_same_goal():
    full, short = make_nav(shortcut=False), make_nav(shortcut=True)
    full.set_goal(35.0, 5.0)
    short.set_goal(35.0, 5.0)
    assert len(short.route.waypoints) < len(full.route.waypoints)
    assert np.allclose(short.route.waypoints[-1, :2], (35.0, 5.0))


def test_waypoints_advance_and_the_goal_is_reached():
    nav = make_nav()
    nav.set_goal(35.0, 5.0)
    seen = []
    for _ in range(200):
        (wx, wy, _), status = nav.update(*nav.pose)
        if status.message == "goal reached":
            break
        seen.append((wx, wy))
        # walk 0.5 m toward the waypoint
        x, y = nav.pose
        d = np.hypot(wx - x, wy - y)
        nav.pose = (x + (wx - x) * min(1, 0.5 / d), y + (wy - y) * min(1, 0.5 / d))
    assert status.level == OK and status.message == "goal reached"
    assert len(set(seen)) == len(nav.route.waypoints)       # every waypoint, in turn
    assert status.values["progress"] == f"{len(nav.route.waypoints)}/{len(nav.route.waypoints)}"


def test_straying_replans_without_repeating_passed_waypoints():
    nav = make_nav(shortcut=False, replan_distance=2.0)
    nav.set_goal(35.0, 5.0)
    first = nav.route.waypoints[0]
    nav.update(first[0], first[1])                         # pass the first waypoint
    assert nav.passed
    _, status = nav.update(first[0] + 3.0, first[1] - 3.5)  # pushed off the path
    assert status.level == WARN and status.message.startswith("replanned (strayed")
    assert nav.replans == 1
    passed = np.array(nav.passed)
    for wx, wy, _ in nav.route.waypoints[:-1]:
        assert np.hypot(*(passed - (wx, wy)).T).min() > nav.config.waypoint_tolerance
    _, status = nav.update(first[0] + 3.0, first[1] - 3.5)
    assert status.level == OK and status.message.startswith("following")


def test_goal_in_a_wall_moves_to_the_nearest_free_cell_within_the_tolerance():
    nav = make_nav(plan_tolerance=1.5)
    status = nav.set_goal(20.0, 5.0)                        # inside the cross wall (+ inflation)
    assert status.level == OK
    gx, gy, _ = nav.route.waypoints[-1]
    assert 0.5 <= np.hypot(gx - 20.0, gy - 5.0) <= 1.5 + 0.25 * np.sqrt(2)   # a cell centre
    assert nav.costmap.cost[nav.costmap.cell_of(gx, gy)] < LETHAL


def test_unreachable_goal_is_an_error_and_the_robot_holds():
    nav = make_nav(plan_tolerance=0.25)
    status = nav.set_goal(20.0, 5.0)                        # inside the cross wall
    assert status.level == ERROR and status.code == PlanError.GOAL_OCCUPIED
    waypoint, status = nav.update(5.0, 5.0, 0.2)
    assert waypoint == (5.0, 5.0, 0.0) and status.level == ERROR
    status = nav.set_goal(200.0, 5.0)
    assert status.code == PlanError.GOAL_OUTSIDE_MAP
    status = nav.set_goal(35.0, 5.0)                        # a good goal plans again
    assert status.level == OK


def test_a_closed_map_replans_and_fails_with_no_path():
    nav = make_nav()
    nav.set_goal(35.0, 5.0)
    closed = corridor_map()
    closed.cost[:, 39:41] = LETHAL
    status = nav.set_map(closed)
    assert status.level == ERROR and status.code == PlanError.NO_VALID_PATH


def test_goal_before_map_waits_then_plans():
    nav = Navigator(NavConfig())
    status = nav.set_goal(35.0, 5.0)
    assert status.level == WARN and status.code == PlanError.NO_MAP
    nav.set_map(corridor_map())
    waypoint, status = nav.update(5.0, 5.0)
    assert nav.route is not None and waypoint is not None


def test_a_non_finite_goal_is_refused_with_its_own_code():
    nav = make_nav()
    status = nav.set_goal(float("nan"), 5.0)
    assert status.level == ERROR and status.code == PlanError.INVALID_GOAL


def test_a_goal_before_the_map_gives_no_waypoint_then_the_same_first_waypoint_as_after_it():
    """Whichever of /map and /goal_pose comes first, the first waypoint is the plan's (a lockstep
    run is the same run either way); before the map there is no waypoint, not a hold at the
    robot's own pose."""
    after = make_nav()
    after.set_goal(35.0, 5.0)
    expected, _ = after.update(5.0, 5.0)
    before = Navigator(NavConfig())
    assert before.update(5.0, 5.0) == (None, before.status)           # no goal yet
    status = before.set_goal(35.0, 5.0)
    assert status.level == WARN and status.code == PlanError.NO_MAP
    waypoint, status = before.update(5.0, 5.0)
    assert waypoint is None and "waiting for /map" in status.message
    assert before.set_map(corridor_map()).message.startswith("planning:")
    waypoint, _ = before.update(5.0, 5.0)
    assert np.allclose(waypoint, expected) and np.hypot(waypoint[0] - 5.0, waypoint[1] - 5.0) > 1.0


def test_a_waypoint_hidden_behind_the_wall_end_gives_the_farthest_path_point_in_view():
    """The robot pushed off the path against the wall's end, with the waypoint round the
    corner: it is told to steer to a point of the path it can see (not into the corner),
    heading on to the waypoint; once the waypoint is in view again, the waypoint itself."""
    from cobra_planner.waypoints import line_of_sight
    nav = make_nav()
    nav.set_goal(35.0, 5.0)
    wps = nav.route.waypoints
    gap = int(np.argmax(wps[:, 1] > 15.0))                 # the waypoint in the gap, past the wall's end
    nav.route.index = gap + 1                              # the one beyond it, on the far side
    wx, wy, _ = nav.route.current
    assert wx > 20.5
    corner = (19.3, 14.2)                                  # against the wall's west face, just below its end
    assert not line_of_sight(nav.obstacles, corner, (wx, wy), LETHAL - 1)
    (tx, ty, tyaw), status = nav.update(*corner)
    assert status.level == OK and (tx, ty) != (wx, wy)
    assert line_of_sight(nav.obstacles, corner, (tx, ty), LETHAL - 1) and ty > 15.0     # above the wall's end
    assert tyaw == np.arctan2(wy - ty, wx - tx)
    assert any(np.hypot(*(nav.route.path - (tx, ty)).T) < 1e-9)                     # a point of the path
    (tx, ty, _), _ = nav.update(19.0, 17.5)                 # in the gap: the waypoint is in view
    assert (tx, ty) == (wx, wy)


def test_planner_parameters_are_checked_against_their_ranges():
    from cobra_planner.navigator import PARAMETERS, check_parameters
    assert set(PARAMETERS) == set(NavConfig.__dataclass_fields__)        # the node's parameters are NavConfig's
    assert check_parameters({"pass_beyond": True, "waypoint_tolerance": 2}).pass_beyond is True
    for bad, match in (({"waypoint_tolerance": -1.0}, "outside"), ({"pass_beyond": 1}, "expected a bool"),
                       ({"pass_beyon": True}, "unknown planner parameter"), ({"grid": "hex"}, "grid")):
        with pytest.raises(ValueError, match=match):
            check_parameters(bad)
