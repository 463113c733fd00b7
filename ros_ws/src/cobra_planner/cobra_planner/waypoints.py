"""Plan on the block grid and follow it waypoint by waypoint (ROS-free core of /planner).

The path of block cells from A* becomes waypoints at the block centres (paper Fig. 4a), the
last one replaced by the goal itself; each waypoint's heading points along the path. The
robot advances to the next waypoint when it comes within ``tolerance`` of the current one
(the goal uses ``goal_tolerance``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cobra_planner.grid_astar import astar


@dataclass(frozen=True)
class Grid:
    resolution: float
    origin: tuple[float, float]
    free: np.ndarray              # (rows, cols) bool, row 0 at y = origin[1]

    @staticmethod
    def from_occupancy(resolution, origin_xy, width, height, data, lethal: int = 50,
                       unknown_free: bool = False) -> "Grid":
        cells = np.asarray(data, dtype=int).reshape(height, width)
        free = (cells >= 0) & (cells < lethal) if not unknown_free else cells < lethal
        return Grid(float(resolution), (float(origin_xy[0]), float(origin_xy[1])), free)

    def cell_of(self, x: float, y: float) -> tuple[int, int]:
        return (int(math.floor((y - self.origin[1]) / self.resolution)),
                int(math.floor((x - self.origin[0]) / self.resolution)))

    def center_of(self, cell: tuple[int, int]) -> tuple[float, float]:
        return (self.origin[0] + (cell[1] + 0.5) * self.resolution,
                self.origin[1] + (cell[0] + 0.5) * self.resolution)


class WaypointPlan:
    def __init__(self, grid: Grid, start_xy, goal_xy, goal_yaw: float = 0.0,
                 tolerance: float = 1.0, goal_tolerance: float = 0.5):
        cells = astar(grid.free, grid.cell_of(*start_xy), grid.cell_of(*goal_xy))
        points = [grid.center_of(c) for c in cells[1:-1]] + [tuple(goal_xy)]
        self.waypoints = []
        prev = tuple(start_xy)
        for i, p in enumerate(points):
            nxt = points[i + 1] if i + 1 < len(points) else None
            yaw = goal_yaw if nxt is None else math.atan2(nxt[1] - prev[1], nxt[0] - prev[0])
            self.waypoints.append((p[0], p[1], yaw))
            prev = p
        self.cells = cells
        self.index = 0
        self.tolerance = tolerance
        self.goal_tolerance = goal_tolerance
        self.reached = False

    @property
    def current(self) -> tuple[float, float, float]:
        return self.waypoints[self.index]

    def update(self, x: float, y: float) -> bool:
        """Advance past every waypoint within tolerance; True when the goal is reached."""
        while not self.reached:
            wx, wy, _ = self.waypoints[self.index]
            last = self.index == len(self.waypoints) - 1
            if math.hypot(wx - x, wy - y) > (self.goal_tolerance if last else self.tolerance):
                break
            if last:
                self.reached = True
            else:
                self.index += 1
        return self.reached

    def distance_left(self, x: float, y: float) -> float:
        wx, wy, _ = self.waypoints[self.index]
        d = math.hypot(wx - x, wy - y)
        for (ax, ay, _), (bx, by, _) in zip(self.waypoints[self.index:], self.waypoints[self.index + 1:]):
            d += math.hypot(bx - ax, by - ay)
        return d
