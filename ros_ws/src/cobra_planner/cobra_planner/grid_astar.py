"""A* on a grid of traversal costs (ROS-free), with a plain Dijkstra as its reference.

The grid holds, per cell, the multiplier of a step's length into it (costmap.traversal):
1 + w * cost / 100, inf for lethal. Moves are 8-connected with no corner cutting (a diagonal
step needs both side cells passable); a step into cell v costs len * trav[v], len = 1 or
sqrt(2) (in cells). The heuristic is the octile distance

    h(n) = (dx + dy) + (sqrt(2) - 2) * min(dx, dy),

admissible and consistent because trav >= 1, so the first time the goal is popped its cost is
optimal (property-tested against ``dijkstra`` in test/test_astar.py). Ties are broken on
(f, h, insertion order), so the same grid always gives the same path.

The search is compiled (numba) and runs in slices of expansions, so Python can stop it at
``max_time`` or ``max_iterations``. Failures raise PlanningFailed with Nav2's
ComputePathToPose error codes where Nav2 has one (PlanError).
"""

from __future__ import annotations

import heapq
import math
import time
from dataclasses import dataclass
from enum import IntEnum

import numba
import numpy as np

SQRT2 = math.sqrt(2.0)
# (d_row, d_col, length) of the 8 moves; orthogonal first.
MOVES = np.array([(-1, 0, 1.0), (1, 0, 1.0), (0, -1, 1.0), (0, 1, 1.0),
                  (-1, -1, SQRT2), (-1, 1, SQRT2), (1, -1, SQRT2), (1, 1, SQRT2)])
SLICE = 20_000            # expansions between two checks of the clock


class PlanError(IntEnum):
    """Nav2's nav2_msgs/action/ComputePathToPose codes; 210-213 are this project's own."""
    NONE = 0
    START_OUTSIDE_MAP = 203
    GOAL_OUTSIDE_MAP = 204
    START_OCCUPIED = 205
    GOAL_OCCUPIED = 206
    TIMEOUT = 207
    NO_VALID_PATH = 208
    MAX_ITERATIONS = 210     # Nav2's Smac reports this as NO_VALID_PATH; we keep it apart
    NO_MAP = 211
    NO_ODOM = 212
    INVALID_GOAL = 213       # a goal pose that is not finite
    LOCALIZATION_LOST = 214  # no /odom for odom_timeout while a goal is active


class PlanningFailed(RuntimeError):
    def __init__(self, code: PlanError, message: str):
        super().__init__(message)
        self.code = code


@dataclass(frozen=True)
class PlanResult:
    cells: np.ndarray         # (n, 2) int (row, col), start to goal
    cost: float               # in cells (multiply by the resolution for metres)
    expanded: int
    start: tuple[int, int]    # the cells searched from and to (moved by the tolerance)
    goal: tuple[int, int]


def octile(a, b) -> float:
    dr, dc = abs(a[0] - b[0]), abs(a[1] - b[1])
    return (dr + dc) + (SQRT2 - 2.0) * min(dr, dc)


# ----------------------------------------------------------------- the compiled search
@numba.njit(cache=True, inline="always")
def _less(hf, hh, hs, i, j):
    if hf[i] != hf[j]:
        return hf[i] < hf[j]
    if hh[i] != hh[j]:
        return hh[i] < hh[j]
    return hs[i] < hs[j]


@numba.njit(cache=True, inline="always")
def _swap(hf, hh, hs, hn, i, j):
    hf[i], hf[j] = hf[j], hf[i]
    hh[i], hh[j] = hh[j], hh[i]
    hs[i], hs[j] = hs[j], hs[i]
    hn[i], hn[j] = hn[j], hn[i]


@numba.njit(cache=True)
def _push(hf, hh, hs, hn, size, f, h, s, n):
    i = size
    hf[i], hh[i], hs[i], hn[i] = f, h, s, n
    while i > 0:                                    # sift up
        p = (i - 1) // 2
        if not _less(hf, hh, hs, i, p):
            break
        _swap(hf, hh, hs, hn, i, p)
        i = p
    return size + 1


@numba.njit(cache=True)
def _pop(hf, hh, hs, hn, size):
    top = hn[0]
    size -= 1
    hf[0], hh[0], hs[0], hn[0] = hf[size], hh[size], hs[size], hn[size]
    i = 0
    while True:                                     # sift down
        a, b, m = 2 * i + 1, 2 * i + 2, i
        if a < size and _less(hf, hh, hs, a, m):
            m = a
        if b < size and _less(hf, hh, hs, b, m):
            m = b
        if m == i:
            break
        _swap(hf, hh, hs, hn, i, m)
        i = m
    return top, size


@numba.njit(cache=True)
def _octile(r, c, gr, gc):
    dr, dc = abs(r - gr), abs(c - gc)
    return (dr + dc) + (1.4142135623730951 - 2.0) * min(dr, dc)


@numba.njit(cache=True)
def _search(trav, goal, moves, g, parent, closed, hf, hh, hs, hn, state, budget):
    """Expand up to ``budget`` nodes. state = [heap size, insertions, expanded].
    Returns 0 when the goal is popped, 1 when the open list is empty, 2 when out of budget."""
    rows, cols = trav.shape
    gr, gc = goal // cols, goal % cols
    size, seq, expanded = state[0], state[1], state[2]
    result = 2
    for _ in range(budget):
        if size == 0:
            result = 1
            break
        n, size = _pop(hf, hh, hs, hn, size)
        if closed[n]:
            continue
        if n == goal:
            result = 0
            break
        closed[n] = 1
        expanded += 1
        r, c = n // cols, n % cols
        for k in range(8):
            dr, dc, length = int(moves[k, 0]), int(moves[k, 1]), moves[k, 2]
            nr, nc = r + dr, c + dc
            if nr < 0 or nr >= rows or nc < 0 or nc >= cols or not np.isfinite(trav[nr, nc]):
                continue
            if dr != 0 and dc != 0 and not (np.isfinite(trav[r + dr, c]) and np.isfinite(trav[r, c + dc])):
                continue                            # no corner cutting
            m = nr * cols + nc
            if closed[m]:
                continue
            ng = g[n] + length * trav[nr, nc]
            if ng < g[m]:
                g[m] = ng
                parent[m] = n
                h = _octile(nr, nc, gr, gc)
                seq += 1
                size = _push(hf, hh, hs, hn, size, ng + h, h, seq, m)
    state[0], state[1], state[2] = size, seq, expanded
    return result


# ----------------------------------------------------------------- the Python side
def nearest_passable(trav: np.ndarray, cell, tolerance_cells: float):
    """The passable cell nearest to ``cell`` within the tolerance (ties: lowest row, col), or None."""
    if np.isfinite(trav[cell]):
        return tuple(cell)
    r = int(math.floor(tolerance_cells))
    rows, cols = trav.shape
    r0, r1, c0, c1 = max(cell[0] - r, 0), min(cell[0] + r + 1, rows), max(cell[1] - r, 0), min(cell[1] + r + 1, cols)
    rr, cc = np.mgrid[r0:r1, c0:c1]
    d = np.hypot(rr - cell[0], cc - cell[1])
    ok = np.isfinite(trav[r0:r1, c0:c1]) & (d <= tolerance_cells + 1e-9)
    if not ok.any():
        return None
    order = np.lexsort((cc[ok], rr[ok], d[ok]))[0]
    return int(rr[ok][order]), int(cc[ok][order])


def _endpoint(trav, cell, tolerance_cells, which):
    rows, cols = trav.shape
    outside, occupied = ((PlanError.START_OUTSIDE_MAP, PlanError.START_OCCUPIED) if which == "start"
                         else (PlanError.GOAL_OUTSIDE_MAP, PlanError.GOAL_OCCUPIED))
    if not (0 <= cell[0] < rows and 0 <= cell[1] < cols):
        raise PlanningFailed(outside, f"{which} cell {tuple(cell)} is outside the {rows}x{cols} map")
    moved = nearest_passable(trav, cell, tolerance_cells)
    if moved is None:
        raise PlanningFailed(occupied, f"{which} cell {tuple(cell)} is lethal and no passable cell lies "
                                       f"within the tolerance of {tolerance_cells:g} cells")
    return moved


def astar(trav: np.ndarray, start, goal, tolerance_cells: float = 0.0,
          max_iterations: int = 1_000_000, max_time: float = 5.0) -> PlanResult:
    """The cheapest path from ``start`` to ``goal`` (cells (row, col)) on ``trav``.

    A start or goal in a lethal cell moves to the nearest passable cell within
    ``tolerance_cells``. Raises PlanningFailed with its PlanError code otherwise.
    """
    trav = np.ascontiguousarray(trav, dtype=np.float64)
    s = _endpoint(trav, start, tolerance_cells, "start")
    t = _endpoint(trav, goal, tolerance_cells, "goal")
    rows, cols = trav.shape
    n = rows * cols
    g = np.full(n, np.inf)
    parent = np.full(n, -1, np.int64)
    closed = np.zeros(n, np.uint8)
    cap = 8 * n + 1
    hf, hh = np.empty(cap), np.empty(cap)
    hs, hn = np.empty(cap, np.int64), np.empty(cap, np.int64)
    si, ti = s[0] * cols + s[1], t[0] * cols + t[1]
    g[si] = 0.0
    h0 = octile(s, t)
    hf[0], hh[0], hs[0], hn[0] = h0, h0, 0, si
    state = np.array([1, 0, 0], np.int64)
    started = time.perf_counter()
    while True:
        budget = min(SLICE, max_iterations - int(state[2]))
        if budget <= 0:
            raise PlanningFailed(PlanError.MAX_ITERATIONS, f"no path within {max_iterations} expansions")
        result = _search(trav, ti, MOVES, g, parent, closed, hf, hh, hs, hn, state, budget)
        if result == 0:
            break
        if result == 1:
            raise PlanningFailed(PlanError.NO_VALID_PATH, f"no path from cell {s} to cell {t}: "
                                                          "the goal is cut off by lethal cells")
        if time.perf_counter() - started > max_time:
            raise PlanningFailed(PlanError.TIMEOUT, f"planning took longer than {max_time:g} s "
                                                    f"({int(state[2])} expansions)")
    path = [ti]
    while path[-1] != si:
        path.append(int(parent[path[-1]]))
    cells = np.array([(k // cols, k % cols) for k in reversed(path)], dtype=np.int64)
    return PlanResult(cells, float(g[ti]), int(state[2]), s, t)


def dijkstra(trav: np.ndarray, start, goal):
    """Reference: plain heapq Dijkstra, same moves and costs. (cost, expanded), cost inf if none."""
    rows, cols = trav.shape
    dist = {tuple(start): 0.0}
    heap = [(0.0, tuple(start))]
    done = set()
    moves = [(int(dr), int(dc), length) for dr, dc, length in MOVES]
    while heap:
        d, (r, c) = heapq.heappop(heap)
        if (r, c) in done:
            continue
        if (r, c) == tuple(goal):
            return d, len(done)
        done.add((r, c))
        for dr, dc, length in moves:
            nr, nc = r + dr, c + dc
            if not (0 <= nr < rows and 0 <= nc < cols) or not math.isfinite(trav[nr, nc]):
                continue
            if dr and dc and not (math.isfinite(trav[r + dr, c]) and math.isfinite(trav[r, c + dc])):
                continue
            nd = d + length * trav[nr, nc]
            if nd < dist.get((nr, nc), math.inf):
                dist[(nr, nc)] = nd
                heapq.heappush(heap, (nd, (nr, nc)))
    return math.inf, len(done)
