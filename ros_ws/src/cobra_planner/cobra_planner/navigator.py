"""The /planner's logic without ROS: map -> costmaps, goal -> plan -> waypoints, odom -> the
waypoint to steer to, replanning and a status for each step.

``Navigator`` is what planner_node.py wraps (and what the in-process evaluation drives):
- ``set_map``: the /map grid is inflated by the robot's half-width (costmap.inflate) and
  coarsened to the paper's 4 m blocks; while a goal is active the route is replanned.
- ``set_goal``: plans from the last pose on the grid named by ``grid`` ("costmap": 0.5 m
  cells, or "block": the paper's blocks), cuts the path into waypoints one block apart and
  shortcuts them where the costmap allows (waypoints.py).
- ``update(x, y)``: advances within ``waypoint_tolerance``, replans when the robot is more
  than ``replan_distance`` from the path ahead, and returns the waypoint (x, y, yaw) with a
  Status. A replan never hands back a waypoint the robot has already passed.
A failure leaves no route: the waypoint is the pose the robot held when it failed (it holds),
the status is ERROR with the reason and its PlanError code, and a new goal or map retries.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from cobra_planner.costmap import Costmap, block_grid, inflate, traversal
from cobra_planner.grid_astar import PlanError, PlanningFailed, astar
from cobra_planner.waypoints import Route, cut, shortcut, with_headings

OK, WARN, ERROR = "OK", "WARN", "ERROR"


@dataclass(frozen=True)
class NavConfig:
    grid: str = "costmap"              # plan on "costmap" (0.5 m cells) or "block" (4 m)
    block_size: float = 4.0            # m, the paper's block
    robot_half_width: float = 0.45     # m: inflation's lethal (inscribed) radius
    inflation_radius: float = 0.85     # m: cost decays to 0 here (the robot's reach from its CoM)
    cost_scaling: float = 3.0          # 1/m: exp(-scaling * (d - half_width))
    cost_weight: float = 3.0           # step cost = length * (1 + w * cost / 100)
    unknown_cost: int = -1             # -1: unknown cells are lethal; 0..99: their cost
    plan_tolerance: float = 1.0        # m: a lethal start/goal moves to a passable cell this near
    waypoint_tolerance: float = 1.0    # m
    goal_tolerance: float = 0.5        # m
    replan_distance: float = 3.0       # m from the path ahead
    pass_beyond: bool = False          # also pass a waypoint the robot is past along the path (Route.beyond)
    shortcut: bool = True
    shortcut_max_cost: int = 60        # a shortcut crosses no cell costlier than this
    max_waypoint_spacing: float = 8.0  # m: a shortcut skips at most to here
    max_iterations: int = 1_000_000
    max_planning_time: float = 5.0     # s of wall time (lockstep runs never come near it)

    def __post_init__(self):
        if self.grid not in ("costmap", "block"):
            raise ValueError(f"grid: expected 'costmap' or 'block', got {self.grid!r}")
        if not 0 <= self.robot_half_width <= self.inflation_radius:
            raise ValueError("need 0 <= robot_half_width <= inflation_radius")


# The /planner node's parameters, NavConfig's fields: (description, range, changeable at run time)
PARAMETERS = {
    "grid": ("plan on 'costmap' (the /map cells) or 'block' (the paper's 4 m blocks)", None, False),
    "block_size": ("the paper's block (m)", (0.5, 20.0), False),
    "robot_half_width": ("inflation: lethal within this distance of a wall (m)", (0.0, 5.0), False),
    "inflation_radius": ("inflation: cost decays to 0 at this distance (m)", (0.0, 10.0), False),
    "cost_scaling": ("inflation: exp(-scaling (d - half width)) (1/m)", (0.0, 100.0), False),
    "cost_weight": ("step cost = length (1 + w cost / 100)", (0.0, 100.0), False),
    "unknown_cost": ("-1: unknown cells are lethal; 0..99: their cost", (-1, 99), False),
    "plan_tolerance": ("a lethal start or goal moves to a passable cell this near (m)", (0.0, 20.0), False),
    "waypoint_tolerance": ("advance to the next waypoint within this distance (m)", (0.05, 10.0), True),
    "goal_tolerance": ("the goal is reached within this distance (m)", (0.05, 10.0), True),
    "replan_distance": ("replan when this far from the path ahead (m)", (0.1, 100.0), True),
    "pass_beyond": ("also pass a waypoint the robot is past along the path (not the goal)", None, False),
    "shortcut": ("shortcut waypoints with line of sight on the costmap", None, False),
    "shortcut_max_cost": ("a shortcut crosses no cell costlier than this", (0, 99), False),
    "max_waypoint_spacing": ("a shortcut skips to at most this far (m)", (0.5, 100.0), False),
    "max_iterations": ("A*: give up after this many expansions", (1, 100_000_000), False),
    "max_planning_time": ("A*: give up after this long (wall s)", (0.001, 600.0), False),
}


def check_parameters(values: dict) -> NavConfig:
    """The NavConfig of ``values`` (planner parameters by name), each checked against its range
    in PARAMETERS; ValueError naming the first that does not fit (as the node's descriptors do)."""
    for name, value in values.items():
        if name not in PARAMETERS:
            raise ValueError(f"unknown planner parameter {name!r}; choose one of {sorted(PARAMETERS)}")
        rng = PARAMETERS[name][1]
        default = getattr(NavConfig, name)
        if type(value) is not type(default) and not (isinstance(default, float) and type(value) is int):
            raise ValueError(f"{name}: expected a {type(default).__name__}, got {value!r}")
        if rng is not None and not rng[0] <= value <= rng[1]:
            raise ValueError(f"{name}: {value!r} is outside [{rng[0]}, {rng[1]}]")
    return NavConfig(**values)


@dataclass
class Status:
    level: str
    message: str
    code: PlanError = PlanError.NONE
    values: dict = field(default_factory=dict)


class Navigator:
    def __init__(self, config: NavConfig = NavConfig()):
        self.config = config
        self.costmap = self.blocks = self.obstacles = None
        self.goal = None                # (x, y, yaw)
        self.route: Route | None = None
        self.pose = None                # last (x, y)
        self.hold = None                # (x, y, yaw) after a failure
        self.passed: list[tuple[float, float]] = []
        self.replans = 0
        self.status = Status(WARN, "waiting for a goal")

    # ---------------------------------------------------------------- inputs
    def set_map(self, costmap: Costmap) -> Status:
        c = self.config
        self.obstacles = costmap                  # what hides a waypoint from the robot (Route.target)
        self.costmap = inflate(costmap, c.robot_half_width, c.inflation_radius, c.cost_scaling)
        self.blocks = block_grid(self.costmap, c.block_size)
        if self.goal is not None and self.pose is not None:
            return self._plan("map changed" if self.route is not None else None)
        return self.status

    def set_goal(self, x: float, y: float, yaw: float = 0.0) -> Status:
        if not all(math.isfinite(v) for v in (x, y, yaw)):
            self.status = Status(ERROR, "failed: the goal pose is not finite", PlanError.INVALID_GOAL)
            return self.status
        self.goal, self.passed, self.replans = (float(x), float(y), float(yaw)), [], 0
        self.route = self.hold = None
        if self.pose is None or self.costmap is None:
            missing = " and ".join(n for n, v in (("/map", self.costmap), ("/odom", self.pose)) if v is None)
            self.status = Status(WARN, f"planning: waiting for {missing}",
                                 PlanError.NO_MAP if self.costmap is None else PlanError.NO_ODOM)
            return self.status
        return self._plan(None)

    def localization_lost(self, silent_s: float) -> Status:
        """No pose for ``silent_s`` while a goal is active: ERROR until the next ``update``
        (the node publishes no waypoint meanwhile, so /local_nav holds)."""
        if self.goal is None or self.status.message == "goal reached":
            return self.status
        self.status = Status(ERROR, f"localization lost: no /odom for {silent_s:g} s", PlanError.LOCALIZATION_LOST)
        return self.status

    def update(self, x: float, y: float, yaw: float = 0.0):
        """The waypoint (x, y, yaw) for the robot at (x, y), and the status; None before a goal or a map."""
        self.pose = (float(x), float(y))
        if self.goal is None:
            return None, self.status
        if self.costmap is None:
            # No map yet: no waypoint at all (not a hold at the robot's pose), so that a goal
            # that came before the map gives the same first waypoint as one that came after it.
            return None, self.status
        if self.route is None and self.hold is None:
            self._plan(None)                  # the goal came before the first /map or /odom
        if self.route is None:
            if self.hold is None:
                self.hold = (float(x), float(y), float(yaw))
            return self.hold, self.status
        passed_before = len(self.route.passed)
        reached = self.route.update(x, y)
        self.passed += self.route.passed[passed_before:]
        if reached:
            self.status = Status(OK, "goal reached", values=self._values(x, y))
            return self.route.current, self.status
        deviation = self.route.deviation(x, y)
        if deviation > self.config.replan_distance:
            self._plan(f"strayed {deviation:.1f} m from the path")
            if self.route is None:
                return self.hold, self.status
        else:
            k, n = self.route.index + 1, len(self.route.waypoints)
            self.status = Status(OK, f"following {k}/{n}", values=self._values(x, y))
        return self.route.target(x, y, self.obstacles), self.status

    # ---------------------------------------------------------------- planning
    def _plan(self, reason: str | None) -> Status:
        c, (x, y), (gx, gy, gyaw) = self.config, self.pose, self.goal
        grid = self.costmap if c.grid == "costmap" else self.blocks
        trav = traversal(grid, c.cost_weight, c.unknown_cost)
        try:
            result = astar(trav, grid.cell_of(x, y), grid.cell_of(gx, gy),
                           tolerance_cells=c.plan_tolerance / grid.resolution if c.grid == "costmap"
                           else max(c.plan_tolerance / grid.resolution, 1.0),
                           max_iterations=c.max_iterations, max_time=c.max_planning_time)
        except PlanningFailed as exc:
            self.route, self.hold = None, (x, y, 0.0)
            self.status = Status(ERROR, f"failed: {exc}", exc.code)
            return self.status
        # The path runs from the robot to the goal itself (or, when the tolerance moved the
        # goal off a lethal cell, to that cell's centre) through the cell centres between.
        path = np.array([grid.center_of(cell) for cell in result.cells])
        path[0] = (x, y)
        if result.goal == grid.cell_of(gx, gy):
            path[-1] = (gx, gy)
        points = path[cut(path, c.block_size)]
        if c.shortcut and len(points) > 1:
            points = points[shortcut((x, y), points, self.costmap, c.shortcut_max_cost, c.max_waypoint_spacing)]
        points = self._not_passed(points)
        self.route = Route(with_headings(points, (x, y), gyaw), path, c.waypoint_tolerance, c.goal_tolerance,
                           c.pass_beyond)
        self.hold = None
        n = len(points)
        if reason is None:
            self.status = Status(OK, f"planning: {n} waypoints, {result.cost * grid.resolution:.1f} m of "
                                     f"cost-weighted path ({result.expanded} cells expanded)",
                                 values=self._values(x, y))
        else:
            self.replans += 1
            self.status = Status(WARN, f"replanned ({reason}): {n} waypoints", values=self._values(x, y))
        return self.status

    def _not_passed(self, points: np.ndarray) -> np.ndarray:
        """Drop waypoints the robot has passed already (the goal always stays)."""
        if not self.passed or len(points) <= 1:
            return points
        passed = np.array(self.passed)
        near = np.hypot(points[:-1, None, 0] - passed[None, :, 0],
                        points[:-1, None, 1] - passed[None, :, 1]).min(axis=1) <= self.config.waypoint_tolerance
        return np.vstack([points[:-1][~near], points[-1:]])

    def _values(self, x, y) -> dict:
        r = self.route
        if r is None:
            return {}
        return {"progress": f"{r.index + 1}/{len(r.waypoints)}",
                "distance_left": f"{r.distance_left(x, y):.2f}", "replans": str(self.replans)}
