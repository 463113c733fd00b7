"""Costmaps for the planner (ROS-free): the /map grid, its inflation and the block grid.

OccupancyGrid semantics as in Nav2: -1 unknown, 0..100 cost, 100 lethal (impassable).
- ``Costmap.from_occupancy`` checks a /map message's fields and keeps them as a 2-D grid,
  row 0 at y = origin[1] (REP-103, row-major like nav_msgs/OccupancyGrid).
- ``inflate`` is Nav2's inflation layer: every cell within ``inscribed_radius`` (the robot's
  half-width) of a lethal cell becomes lethal, and cells out to ``inflation_radius`` get
  cost 99 * exp(-cost_scaling * (d - inscribed_radius)), kept when higher than their own.
- ``block_grid`` is the paper's grid of 4 m blocks: a block is lethal when most of its cells
  are, unknown when all are, else the mean cost of its passable cells.
- ``traversal`` turns costs into what A* multiplies distance by: 1 + w * cost / 100, inf for
  lethal cells; unknown cells are lethal, or cost ``unknown_cost``, as configured.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

LETHAL = 100
UNKNOWN = -1


@dataclass(frozen=True)
class Costmap:
    resolution: float                # m per cell
    origin: tuple[float, float]      # world (x, y) of cell (0, 0)'s corner
    cost: np.ndarray                 # (rows, cols) int16: -1 unknown, 0..100

    @staticmethod
    def from_occupancy(resolution, origin_xy, width: int, height: int, data) -> "Costmap":
        """A costmap from nav_msgs/OccupancyGrid fields; ValueError names what is wrong."""
        if not (isinstance(resolution, (int, float)) and math.isfinite(resolution) and resolution > 0):
            raise ValueError(f"map resolution must be a positive number of metres, got {resolution!r}")
        if not all(math.isfinite(v) for v in origin_xy):
            raise ValueError(f"map origin must be finite, got {tuple(origin_xy)}")
        cells = np.asarray(data, dtype=np.int16)
        if width <= 0 or height <= 0 or cells.size != width * height:
            raise ValueError(f"map data has {cells.size} cells, but width x height = {width} x {height}")
        if cells.size and (cells.min() < UNKNOWN or cells.max() > LETHAL):
            raise ValueError(f"map data must lie in -1..100, got {int(cells.min())}..{int(cells.max())}")
        return Costmap(float(resolution), (float(origin_xy[0]), float(origin_xy[1])),
                       cells.reshape(height, width))

    @property
    def shape(self) -> tuple[int, int]:
        return self.cost.shape

    def cell_of(self, x: float, y: float) -> tuple[int, int]:
        """The (row, col) of a point; a point far off the map (up to inf) maps to a cell just
        outside it, never to an integer overflow."""
        rows, cols = self.shape
        r = (y - self.origin[1]) / self.resolution
        c = (x - self.origin[0]) / self.resolution
        return (int(math.floor(min(max(r, -1.0), rows))) if r == r else -1,
                int(math.floor(min(max(c, -1.0), cols))) if c == c else -1)

    def center_of(self, cell) -> tuple[float, float]:
        return (self.origin[0] + (cell[1] + 0.5) * self.resolution,
                self.origin[1] + (cell[0] + 0.5) * self.resolution)

    def in_bounds(self, cell) -> bool:
        return 0 <= cell[0] < self.shape[0] and 0 <= cell[1] < self.shape[1]

    def lethal(self, unknown_is_lethal: bool = True) -> np.ndarray:
        return (self.cost >= LETHAL) | ((self.cost == UNKNOWN) & unknown_is_lethal)


def _disk_offsets(radius_cells: float):
    r = int(math.floor(radius_cells))
    dy, dx = np.mgrid[-r:r + 1, -r:r + 1]
    d = np.hypot(dy, dx)
    keep = d <= radius_cells + 1e-9
    return dy[keep], dx[keep], d[keep]


def inflate(costmap: Costmap, inscribed_radius: float, inflation_radius: float,
            cost_scaling: float) -> Costmap:
    """Nav2's inflation layer on the lethal cells (unknown cells are left as they are)."""
    if not 0.0 <= inscribed_radius <= inflation_radius:
        raise ValueError(f"need 0 <= inscribed_radius ({inscribed_radius}) <= inflation_radius "
                         f"({inflation_radius})")
    res = costmap.resolution
    lethal = costmap.cost >= LETHAL
    rows, cols = lethal.shape
    # Distance (in cells) from each cell to the nearest lethal cell within the radius, by
    # shifting the lethal mask over the disk of offsets: one vectorised pass per offset.
    dist = np.full(lethal.shape, np.inf)
    padded = np.pad(lethal, int(math.floor(inflation_radius / res)) + 1)
    pad = (padded.shape[0] - rows) // 2
    for dy, dx, d in zip(*_disk_offsets(inflation_radius / res)):
        window = padded[pad + dy:pad + dy + rows, pad + dx:pad + dx + cols]
        np.minimum(dist, np.where(window, d, np.inf), out=dist)
    dist_m = dist * res
    inflated = np.where(dist_m <= inscribed_radius, LETHAL,
                        np.floor(99.0 * np.exp(-cost_scaling * np.maximum(dist_m - inscribed_radius, 0.0))))
    inflated = np.where(np.isfinite(dist), inflated, 0).astype(np.int16)
    known = costmap.cost != UNKNOWN
    cost = np.where(known, np.maximum(costmap.cost, inflated), costmap.cost)
    cost[lethal] = LETHAL
    return Costmap(res, costmap.origin, cost.astype(np.int16))


def block_grid(costmap: Costmap, block: float) -> Costmap:
    """The coarse grid of ``block`` m blocks over the costmap (a partial last row/column kept)."""
    k = int(round(block / costmap.resolution))
    if k < 1 or abs(k * costmap.resolution - block) > 1e-6:
        raise ValueError(f"block {block} m is not a whole number of {costmap.resolution} m cells")
    rows, cols = costmap.shape
    br, bc = math.ceil(rows / k), math.ceil(cols / k)
    padded = np.full((br * k, bc * k), UNKNOWN, np.int16)
    padded[:rows, :cols] = costmap.cost
    tiles = padded.reshape(br, k, bc, k).transpose(0, 2, 1, 3).reshape(br, bc, k * k)
    present = np.zeros_like(padded, dtype=bool)
    present[:rows, :cols] = True
    n_cells = present.reshape(br, k, bc, k).sum(axis=(1, 3))
    n_lethal = (tiles >= LETHAL).sum(axis=-1)
    passable = (tiles >= 0) & (tiles < LETHAL)
    n_pass = passable.sum(axis=-1)
    mean = np.where(n_pass > 0, (tiles * passable).sum(axis=-1) / np.maximum(n_pass, 1), 0.0)
    cost = np.where(n_lethal * 2 > n_cells, LETHAL, np.where(n_pass > 0, np.round(mean), UNKNOWN))
    return Costmap(k * costmap.resolution, costmap.origin, cost.astype(np.int16))


def traversal(costmap: Costmap, cost_weight: float, unknown_cost: int = -1) -> np.ndarray:
    """float64 multiplier of each cell's step length for A*: 1 + w * cost / 100; inf = lethal.
    ``unknown_cost`` < 0 makes unknown cells lethal (Nav2's allow_unknown: false)."""
    if not -1 <= unknown_cost < LETHAL:
        raise ValueError(f"unknown_cost must be -1 (lethal) or 0..99, got {unknown_cost}")
    cost = costmap.cost.astype(np.float64)
    if unknown_cost >= 0:
        cost = np.where(costmap.cost == UNKNOWN, unknown_cost, cost)
    out = 1.0 + cost_weight * cost / 100.0
    out[(cost >= LETHAL) | (cost < 0)] = np.inf
    return out
