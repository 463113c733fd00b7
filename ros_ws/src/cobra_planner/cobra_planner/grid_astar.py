"""A* on an occupancy grid (ROS-free). The planner issue extends it (costs, tolerance, codes).

8-connected without corner cutting (a diagonal step needs both side cells free), octile
heuristic h = (dx + dy) + (sqrt(2) - 2) min(dx, dy), which is admissible and consistent for
these moves, and deterministic tie-breaking on (f, h, insertion order).
"""

from __future__ import annotations

import heapq
import math

import numpy as np

SQRT2 = math.sqrt(2.0)
MOVES = [(-1, 0, 1.0), (1, 0, 1.0), (0, -1, 1.0), (0, 1, 1.0),
         (-1, -1, SQRT2), (-1, 1, SQRT2), (1, -1, SQRT2), (1, 1, SQRT2)]


class NoPath(RuntimeError):
    pass


def octile(a, b) -> float:
    dr, dc = abs(a[0] - b[0]), abs(a[1] - b[1])
    return (dr + dc) + (SQRT2 - 2.0) * min(dr, dc)


def astar(free: np.ndarray, start: tuple[int, int], goal: tuple[int, int]) -> list[tuple[int, int]]:
    """Cells from start to goal (both included) on the boolean grid ``free`` (row, col)."""
    rows, cols = free.shape
    for name, cell in (("start", start), ("goal", goal)):
        if not (0 <= cell[0] < rows and 0 <= cell[1] < cols):
            raise NoPath(f"{name} {cell} is outside the {rows}x{cols} grid")
        if not free[cell]:
            raise NoPath(f"{name} {cell} is in an occupied cell")
    g = {start: 0.0}
    parent = {start: None}
    counter = 0
    heap = [(octile(start, goal), octile(start, goal), counter, start)]
    closed = set()
    while heap:
        _, _, _, cell = heapq.heappop(heap)
        if cell in closed:
            continue
        if cell == goal:
            path = [cell]
            while parent[path[-1]] is not None:
                path.append(parent[path[-1]])
            return path[::-1]
        closed.add(cell)
        r, c = cell
        for dr, dc, cost in MOVES:
            nr, nc = r + dr, c + dc
            if not (0 <= nr < rows and 0 <= nc < cols) or not free[nr, nc]:
                continue
            if dr and dc and not (free[r + dr, c] and free[r, c + dc]):
                continue                        # no corner cutting
            ng = g[cell] + cost
            if ng < g.get((nr, nc), math.inf):
                g[(nr, nc)] = ng
                parent[(nr, nc)] = cell
                h = octile((nr, nc), goal)
                counter += 1
                heapq.heappush(heap, (ng + h, h, counter, (nr, nc)))
    raise NoPath(f"no path from {start} to {goal}")
