# /local_nav node parameters (ranges: the ParameterDescriptors in cobra_local_nav/local_nav_node.py).
local_nav:
  ros__parameters:
    policy: scripted_sidewinding   # not yet "adaptive": decSAC crosses no cave; sidewinding crosses 4 of 5, the fastest (README "Evaluation", results/REPORT.md)
    policy_period: 0.5             # s of sim time between policy steps
    joint_range: 1.5708            # rad, targets are clipped to +/- this
