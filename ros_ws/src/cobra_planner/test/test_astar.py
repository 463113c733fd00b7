import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from hypothesis.extra.numpy import arrays

from cobra_planner.grid_astar import SLICE, PlanError, PlanningFailed, astar, dijkstra


def path_cost(trav, cells):
    total = 0.0
    for (r0, c0), (r1, c1) in zip(cells[:-1], cells[1:]):
        dr, dc = abs(r1 - r0), abs(c1 - c0)
        assert max(dr, dc) == 1, "steps are to one of the 8 neighbours"
        if dr and dc:
            assert np.isfinite(trav[r0, c1]) and np.isfinite(trav[r1, c0]), "no corner cutting"
        total += math.hypot(dr, dc) * trav[r1, c1]
    return total


grids = arrays(np.float64, st.tuples(st.integers(2, 14), st.integers(2, 14)),
               elements=st.sampled_from([1.0, 1.0, 1.0, 1.5, 2.5, 4.0, np.inf]))


@settings(max_examples=300, deadline=None)
@given(grids, st.data())
def test_astar_is_optimal_against_dijkstra(trav, data):
    rows, cols = trav.shape
    start = (data.draw(st.integers(0, rows - 1)), data.draw(st.integers(0, cols - 1)))
    goal = (data.draw(st.integers(0, rows - 1)), data.draw(st.integers(0, cols - 1)))
    trav[start] = trav[goal] = 1.0
    best, _ = dijkstra(trav, start, goal)
    if math.isinf(best):
        with pytest.raises(PlanningFailed) as err:
            astar(trav, start, goal)
        assert err.value.code == PlanError.NO_VALID_PATH
        return
    result = astar(trav, start, goal)
    assert result.cost == pytest.approx(best, rel=1e-12)
    assert tuple(result.cells[0]) == start and tuple(result.cells[-1]) == goal
    assert path_cost(trav, [tuple(c) for c in result.cells]) == pytest.approx(best, rel=1e-12)


def test_same_grid_same_path():
    rng = np.random.default_rng(0)
    trav = np.where(rng.random((60, 60)) < 0.2, np.inf, 1.0)      # many equal-cost paths
    trav[0, 0] = trav[59, 59] = 1.0
    a, b = astar(trav, (0, 0), (59, 59)), astar(trav.copy(), (0, 0), (59, 59))
    assert np.array_equal(a.cells, b.cells)


def test_no_corner_cutting_between_diagonal_walls():
    trav = np.ones((2, 2))
    trav[0, 1] = trav[1, 0] = np.inf
    with pytest.raises(PlanningFailed) as err:
        astar(trav, (0, 0), (1, 1))
    assert err.value.code == PlanError.NO_VALID_PATH


def test_cost_makes_the_path_go_around():
    trav = np.ones((5, 9))
    trav[0:4, 4] = 50.0                      # an expensive strip with a cheap gap at the bottom row
    result = astar(trav, (0, 0), (0, 8))
    assert (4, 4) in map(tuple, result.cells)      # through the gap, not the strip
    assert result.cost < 50.0


@pytest.mark.parametrize("start,goal,code", [
    ((-1, 0), (2, 2), PlanError.START_OUTSIDE_MAP),
    ((0, 0), (2, 9), PlanError.GOAL_OUTSIDE_MAP),
    ((1, 1), (2, 2), PlanError.START_OCCUPIED),
    ((0, 0), (3, 3), PlanError.GOAL_OCCUPIED),
])
def test_each_failure_has_its_code(start, goal, code):
    trav = np.ones((5, 5))
    trav[1, 1] = np.inf
    trav[2:5, 3:5] = np.inf
    with pytest.raises(PlanningFailed) as err:
        astar(trav, start, goal)
    assert err.value.code == code and str(err.value)


def test_goal_tolerance_finds_the_nearest_passable_cell():
    trav = np.ones((7, 7))
    trav[3:6, 3:6] = np.inf                 # goal (4, 4) is lethal; (4, 2) is 2 cells away, (2, 4) too
    result = astar(trav, (0, 0), (4, 4), tolerance_cells=2.0)
    assert result.goal in ((2, 4), (4, 2)) and tuple(result.cells[-1]) == result.goal
    assert result.goal == (2, 4)            # ties: the lowest row first
    with pytest.raises(PlanningFailed) as err:
        astar(trav, (0, 0), (4, 4), tolerance_cells=1.0)
    assert err.value.code == PlanError.GOAL_OCCUPIED


def test_iteration_and_time_limits():
    trav = np.ones((300, 300))
    with pytest.raises(PlanningFailed) as err:
        astar(trav, (0, 0), (299, 299), max_iterations=50)
    assert err.value.code == PlanError.MAX_ITERATIONS
    trav[1:, 150] = np.inf
    trav[0, 150] = np.inf                   # cut off: the search must exhaust 45k cells, more than
    with pytest.raises(PlanningFailed) as err:  # one slice of SLICE expansions between clock checks
        astar(trav, (0, 0), (299, 299), max_time=0.0)
    assert SLICE < 300 * 150 and err.value.code == PlanError.TIMEOUT
    with pytest.raises(PlanningFailed) as err:  # and with time enough, it finds there is no path
        astar(trav, (0, 0), (299, 299))
    assert err.value.code == PlanError.NO_VALID_PATH
