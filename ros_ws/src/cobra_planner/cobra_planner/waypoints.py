"""From an A* path to the waypoints the local policy steers to (ROS-free).

Paper Fig. 4a: the path is cut into contiguous waypoints one block apart. Here
- ``cut`` keeps the first path point at or past every multiple of ``spacing`` (one block,
  4 m) of arc length, and the goal;
- ``shortcut`` then drops a waypoint where the straight segment that skips it is safe on the
  costmap (every cell it crosses passable and no costlier than ``max_cost``) and no longer
  than ``max_spacing``;
- ``with_headings`` gives each waypoint the heading of the path leaving it (the goal keeps
  the goal pose's yaw): the local policy's goal is a pose.
``Route`` follows the result: it advances within ``tolerance`` (the goal: ``goal_tolerance``),
with ``pass_beyond`` also once the robot is past the waypoint along the path (not the goal),
measures how far the robot is from the path still ahead, and the distance left, and
``Route.target`` gives the pose to steer to: the waypoint, or, where a wall hides it from the
robot, the farthest point of the path to it still in view.
"""

from __future__ import annotations

import math

import numpy as np

from cobra_planner.costmap import LETHAL


def cut(points: np.ndarray, spacing: float) -> np.ndarray:
    """Indices of ``points`` (n, 2) one ``spacing`` of arc length apart, the last one included."""
    if len(points) < 2:
        return np.array([len(points) - 1])
    arc = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(points, axis=0).T))])
    marks = np.arange(spacing, arc[-1], spacing)
    idx = np.unique(np.searchsorted(arc, marks - 1e-9))
    idx = idx[idx < len(points) - 1]
    return np.append(idx, len(points) - 1)


def segment_cells(a, b, origin, resolution) -> np.ndarray:
    """(row, col) of every cell the segment a-b passes through, sampled at resolution / 4."""
    n = max(int(math.ceil(math.hypot(b[0] - a[0], b[1] - a[1]) / (resolution / 4))), 1)
    t = np.linspace(0.0, 1.0, n + 1)
    xs, ys = a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])
    rows, cols = np.floor((ys - origin[1]) / resolution), np.floor((xs - origin[0]) / resolution)
    return np.column_stack([rows, cols]).astype(int)


def line_of_sight(costmap, a, b, max_cost: int) -> bool:
    cells = segment_cells(a, b, costmap.origin, costmap.resolution)
    rows, cols = costmap.shape
    if (cells < 0).any() or (cells[:, 0] >= rows).any() or (cells[:, 1] >= cols).any():
        return False
    cost = costmap.cost[cells[:, 0], cells[:, 1]]
    return bool(((cost >= 0) & (cost <= max_cost)).all())


def shortcut(start, points: np.ndarray, costmap, max_cost: int, max_spacing: float) -> np.ndarray:
    """Indices of the waypoints kept: greedily the farthest one visible from the last kept."""
    keep, anchor, i = [], np.asarray(start, float), 0
    while i < len(points):
        j = i
        for k in range(len(points) - 1, i, -1):
            if (math.hypot(*(points[k] - anchor)) <= max_spacing
                    and line_of_sight(costmap, anchor, points[k], max_cost)):
                j = k
                break
        keep.append(j)
        anchor, i = points[j], j + 1
    return np.array(keep, dtype=int)


def with_headings(points: np.ndarray, start, goal_yaw: float) -> np.ndarray:
    """(n, 3) x, y, yaw: the heading from each waypoint to the next; the goal keeps goal_yaw."""
    out = np.zeros((len(points), 3))
    out[:, :2] = points
    if len(points) > 1:
        d = np.diff(points, axis=0)
        out[:-1, 2] = np.arctan2(d[:, 1], d[:, 0])
    out[-1, 2] = goal_yaw
    return out


def distance_to_polyline(p, poly: np.ndarray) -> float:
    """Euclidean distance from point p to the polyline through ``poly`` (n, 2)."""
    p = np.asarray(p, float)
    if len(poly) == 1:
        return float(np.hypot(*(poly[0] - p)))
    a, b = poly[:-1], poly[1:]
    ab = b - a
    t = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-12), 0, 1)
    closest = a + t[:, None] * ab
    return float(np.min(np.hypot(*(closest - p).T)))


class Route:
    """Waypoints (n, 3) and the path they came from (m, 2), followed from ``index``."""

    def __init__(self, waypoints: np.ndarray, path: np.ndarray, tolerance: float, goal_tolerance: float,
                 pass_beyond: bool = False):
        self.waypoints = np.asarray(waypoints, float)
        self.path = np.asarray(path, float)
        self.tolerance, self.goal_tolerance, self.pass_beyond = tolerance, goal_tolerance, bool(pass_beyond)
        self.index = 0
        self.reached = False
        self.passed: list[tuple[float, float]] = []

    @property
    def current(self) -> tuple[float, float, float]:
        return tuple(float(v) for v in self.waypoints[self.index])

    def update(self, x: float, y: float) -> bool:
        """Advance past every waypoint within tolerance, and with ``pass_beyond`` past every
        waypoint but the goal that the robot is past along the path (``beyond``); True once
        the goal is reached."""
        while not self.reached:
            wx, wy, _ = self.waypoints[self.index]
            last = self.index == len(self.waypoints) - 1
            if math.hypot(wx - x, wy - y) > (self.goal_tolerance if last else self.tolerance) \
                    and (last or not self.pass_beyond or not self.beyond(x, y)):
                break
            self.passed.append((float(wx), float(wy)))
            if last:
                self.reached = True
            else:
                self.index += 1
        return self.reached

    def target(self, x: float, y: float, obstacles) -> tuple[float, float, float]:
        """The pose to steer to from (x, y): the current waypoint where the straight line to it
        is clear of ``obstacles`` (a Costmap: its lethal and unknown cells block the view), else
        the farthest point of the path up to that waypoint that is in view, heading to the
        waypoint (a carrot around the corner that hides it: a robot pushed off the path toward
        a wall corner would otherwise steer into the corner). With nothing in view, the waypoint."""
        wx, wy, _ = self.current
        if line_of_sight(obstacles, (x, y), (wx, wy), LETHAL - 1):
            return self.current
        anchor = self.passed[-1] if self.passed else self.path[0]
        first = int(np.argmin(np.hypot(*(self.path - anchor).T)))
        last = first + int(np.argmin(np.hypot(*(self.path[first:] - (wx, wy)).T)))
        near = first + int(np.argmin(np.hypot(*(self.path[first:last + 1] - (x, y)).T)))
        for k in range(last, near - 1, -1):
            px, py = self.path[k]
            if line_of_sight(obstacles, (x, y), (px, py), LETHAL - 1):
                return (float(px), float(py), math.atan2(wy - py, wx - px))
        return self.current

    def beyond(self, x: float, y: float) -> bool:
        """Whether the robot at (x, y) is past the current waypoint along the path: the point of
        the path nearest to it, between the last waypoint passed and the next waypoint, lies
        after the current one. A robot carried past a waypoint (a slide down a slope, a turn cut
        short) goes on to the next instead of turning back to it, which on a slope it may not
        climb to (results/cave_patches/README.md)."""
        anchor = self.passed[-1] if self.passed else self.path[0]
        first = int(np.argmin(np.hypot(*(self.path - anchor).T)))
        here = first + int(np.argmin(np.hypot(*(self.path[first:] - self.waypoints[self.index, :2]).T)))
        nxt = here + int(np.argmin(np.hypot(*(self.path[here:] - self.waypoints[self.index + 1, :2]).T)))
        near = first + int(np.argmin(np.hypot(*(self.path[first:nxt + 1] - (x, y)).T)))
        return near > here

    def deviation(self, x: float, y: float) -> float:
        """How far the robot is from the path still ahead: the path from the point nearest to
        the last waypoint passed (or from its start) to the goal."""
        anchor = self.passed[-1] if self.passed else self.path[0]
        k = int(np.argmin(np.hypot(*(self.path - anchor).T)))
        return distance_to_polyline((x, y), self.path[k:])

    def distance_left(self, x: float, y: float) -> float:
        pts = np.vstack([[x, y], self.waypoints[self.index:, :2]])
        return float(np.sum(np.hypot(*np.diff(pts, axis=0).T)))
