# /planner node parameters.
planner:
  ros__parameters:
    waypoint_tolerance: 1.0   # m: advance to the next waypoint within this distance
    goal_tolerance: 0.5       # m: the goal is reached within this distance
