"""Global navigation for COBRA: A* over the cave's block grid (filled by the planner issue)."""
