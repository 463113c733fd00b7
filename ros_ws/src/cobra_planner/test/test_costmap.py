import numpy as np
import pytest

from cobra_planner.costmap import LETHAL, UNKNOWN, Costmap, block_grid, inflate, traversal


def grid(cost, res=0.5):
    return Costmap(res, (0.0, 0.0), np.asarray(cost, np.int16))


def test_from_occupancy_checks_the_message():
    cm = Costmap.from_occupancy(0.5, (1.0, 2.0), 3, 2, [0, 10, 100, -1, 0, 0])
    assert cm.shape == (2, 3) and cm.cost[0, 2] == LETHAL and cm.cost[1, 0] == UNKNOWN
    assert cm.cell_of(1.1, 2.6) == (1, 0) and cm.center_of((1, 0)) == (1.25, 2.75)
    with pytest.raises(ValueError, match="width x height"):
        Costmap.from_occupancy(0.5, (0, 0), 3, 3, [0] * 6)
    with pytest.raises(ValueError, match="-1..100"):
        Costmap.from_occupancy(0.5, (0, 0), 2, 1, [0, 120])
    with pytest.raises(ValueError, match="resolution"):
        Costmap.from_occupancy(0.0, (0, 0), 2, 1, [0, 0])


def test_inflation_is_lethal_within_the_half_width_and_decays_beyond():
    cost = np.zeros((21, 21), np.int16)
    cost[10, 10] = LETHAL
    out = inflate(grid(cost), inscribed_radius=1.0, inflation_radius=2.5, cost_scaling=2.0).cost
    d = np.hypot(*np.mgrid[-10:11, -10:11]) * 0.5
    assert (out[d <= 1.0] == LETHAL).all()
    ring = (d > 1.0) & (d <= 2.5)
    expect = np.floor(99 * np.exp(-2.0 * (d[ring] - 1.0)))
    assert np.array_equal(out[ring], expect)
    assert (out[d > 2.5 + 1e-9] == 0).all()


def test_inflation_keeps_higher_costs_and_unknown_cells():
    cost = np.full((5, 5), 70, np.int16)
    cost[0, 0], cost[4, 4] = LETHAL, UNKNOWN
    out = inflate(grid(cost), 0.5, 1.0, 10.0).cost
    assert out[4, 4] == UNKNOWN and out[2, 2] == 70 and out[0, 1] == LETHAL


def test_block_grid_aggregates_cells():
    cost = np.zeros((16, 12), np.int16)       # 2 x 1.5 blocks of 8 cells (4 m)
    cost[0:8, 0:8] = LETHAL                   # block (0, 0): lethal
    cost[8:16, 0:8] = 30                      # block (1, 0): mean 30
    cost[8:16, 8:12] = UNKNOWN                # block (1, 1), half width: all unknown
    blocks = block_grid(grid(cost), 4.0)
    assert blocks.resolution == 4.0 and blocks.shape == (2, 2)
    assert blocks.cost.tolist() == [[LETHAL, 0], [30, UNKNOWN]]


def test_traversal_multiplier_and_unknown_handling():
    cm = grid([[0, 50, 100, -1]])
    assert traversal(cm, 2.0).tolist() == [[1.0, 2.0, np.inf, np.inf]]
    assert traversal(cm, 2.0, unknown_cost=25).tolist() == [[1.0, 2.0, np.inf, 1.5]]
    with pytest.raises(ValueError, match="unknown_cost"):
        traversal(cm, 1.0, unknown_cost=100)


def test_a_point_far_off_the_map_is_a_cell_outside_it_not_an_overflow():
    import math
    from cobra_planner.costmap import Costmap
    cm = Costmap.from_occupancy(0.5, (0.0, 0.0), 4, 3, [0] * 12)
    for x, y in ((1e308, 1.0), (-1e308, 1.0), (1.0, math.inf), (math.nan, 1.0)):
        assert not cm.in_bounds(cm.cell_of(x, y))
    assert cm.cell_of(1.2, 0.7) == (1, 2)
