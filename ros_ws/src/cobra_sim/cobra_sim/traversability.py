"""The world's traversability grid: what /cobra_sim publishes as /map.

Ground truth stands in for a mapping stack here, as /odom stands in for localization. The
heightfield is cut into square cells of ``resolution`` (0.5 m: 5 x 5 samples of the 0.1 m
heightfield plus the shared edge, so 6 x 6). Each cell is scored from
- slope: the tilt of the least-squares plane z = a x + b y + c through its samples,
  slope = atan(hypot(a, b));
- roughness: the RMS of the samples about that plane (m).
Its cost (nav_msgs/OccupancyGrid terms, 0 free .. 100 lethal) is set by its worse feature:

    cost = ceil(99 * max(slope / lethal_slope, roughness / lethal_roughness)),

and it is lethal (100) where either ratio reaches 1 or the cell lies on a wall block. The
limits live in config/worlds.yaml (``traversability``) with their sources.
"""

from __future__ import annotations

import math

import numpy as np

LETHAL = 100


def plane_fit_operator(n: int, cell: float) -> tuple[np.ndarray, np.ndarray]:
    """(P, A): P (3, n*n) maps the samples of an n x n patch to the plane's (a, b, c);
    A (n*n, 3) maps (a, b, c) back to the fitted heights."""
    coords = (np.arange(n) - (n - 1) / 2) * cell
    ys, xs = np.meshgrid(coords, coords, indexing="ij")
    A = np.column_stack([xs.ravel(), ys.ravel(), np.ones(n * n)])
    return np.linalg.pinv(A), A


def score_cells(heights: np.ndarray, cell: float, resolution: float) -> tuple[np.ndarray, np.ndarray]:
    """Slope (rad) and roughness (m) of every ``resolution`` cell of the heightfield.

    The grid covers whole cells only: (ny - 1) * cell // resolution rows, likewise columns.
    """
    step = int(round(resolution / cell))
    if step < 1 or abs(step * cell - resolution) > 1e-9:
        raise ValueError(f"traversability resolution {resolution} m is not a whole number of "
                         f"{cell} m heightfield cells")
    ny, nx = heights.shape
    rows, cols = (ny - 1) // step, (nx - 1) // step
    n = step + 1
    r_idx = np.add.outer(step * np.arange(rows), np.arange(n))          # (rows, n)
    c_idx = np.add.outer(step * np.arange(cols), np.arange(n))          # (cols, n)
    patches = heights[r_idx[:, :, None, None], c_idx[None, None, :, :]]  # (rows, n, cols, n)
    patches = patches.transpose(0, 2, 1, 3).reshape(rows, cols, n * n)
    P, A = plane_fit_operator(n, cell)
    coef = patches @ P.T                                                 # (rows, cols, 3)
    slope = np.arctan(np.hypot(coef[..., 0], coef[..., 1]))
    roughness = np.sqrt(np.mean((patches - coef @ A.T) ** 2, axis=-1))
    return slope, roughness


def traversability_grid(world, cfg: dict) -> dict:
    """The grid in nav_msgs/OccupancyGrid terms (REP-103 units, row-major from y = origin).

    Keys: resolution (m/cell), width, height (cells), origin (x, y) of cell (0, 0)'s corner,
    data (int8 array, 0..100), and slope_deg / roughness (float arrays) for reports.
    """
    resolution = float(cfg["resolution"])
    slope, rough = score_cells(world.heights, world.cell, resolution)
    ratio = np.maximum(slope / math.radians(cfg["lethal_slope_deg"]), rough / cfg["lethal_roughness"])
    cost = np.minimum(np.ceil(99.0 * ratio), 99).astype(np.int8)
    cost[ratio >= 1.0] = LETHAL
    if world.blocks is not None:
        rows, cols = cost.shape
        per_block = int(round(world.block / resolution))
        brow = np.minimum(np.arange(rows) // per_block, world.blocks.shape[0] - 1)
        bcol = np.minimum(np.arange(cols) // per_block, world.blocks.shape[1] - 1)
        cost[world.blocks[np.ix_(brow, bcol)] != 0] = LETHAL
    return {"resolution": resolution, "width": cost.shape[1], "height": cost.shape[0],
            "origin": tuple(world.origin), "data": cost,
            "slope_deg": np.degrees(slope), "roughness": rough}
