# /planner node parameters (ranges: PARAMETERS in cobra_planner/planner_node.py; the logic:
# cobra_planner/navigator.py). README "Planner" says where each default comes from.
planner:
  ros__parameters:
    grid: costmap              # plan on 'costmap' (/map's 0.5 m cells) or 'block' (the paper's 4 m blocks)
    block_size: 4.0            # m: the paper's block; waypoints are cut one block apart
    # Inflation (Nav2's inflation layer). Measured by tests/test_planner_footprint.py over the
    # four scripted gaits on flat ground: the body reaches 0.35 m sideways of its axis and
    # 0.76 m from its CoM, plus the 0.05 m link radius.
    robot_half_width: 0.45     # m: lethal within this distance of a lethal cell (0.40 measured, rounded up)
    inflation_radius: 0.85     # m: the cost decays to 0 here (0.81 measured, rounded up)
    cost_scaling: 3.0          # 1/m: cost 99 exp(-scaling (d - half width)) beyond the half width
    cost_weight: 3.0           # step cost = length (1 + w cost / 100): a cost-100 detour is worth 4x
    unknown_cost: -1           # -1: unknown cells are lethal (Nav2 allow_unknown: false)
    plan_tolerance: 1.0        # m: a lethal start/goal moves to the nearest passable cell this near
    waypoint_tolerance: 1.0    # m: advance to the next waypoint within this distance
    goal_tolerance: 0.5        # m: the goal is reached within this distance
    replan_distance: 3.0       # m: replan when the robot is this far from the path ahead
    # Also pass a waypoint the robot is past along the path (the goal still needs its
    # tolerance). Off: on the plain caves 0-24 it cost decSAC 2 arrivals (wall corners after a
    # replan); on cave floors with descents robots slid past their waypoint and turned back up
    # the slope for good without it (results/cave_patches/README.md).
    pass_beyond: false
    shortcut: true
    shortcut_max_cost: 60
    max_waypoint_spacing: 8.0  # m: two blocks
    max_iterations: 1000000
    max_planning_time: 5.0     # wall s
