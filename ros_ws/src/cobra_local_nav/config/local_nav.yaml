# /local_nav node parameters (ranges: the ParameterDescriptors in cobra_local_nav/local_nav_node.py).
local_nav:
  ros__parameters:
    policy: residual_T1            # crosses all 5 evaluation caves in 311-368 s, steered sidewinding 4 of 5 in 473-704 s (docs/residual_gaits.md); decSAC ("adaptive") none
    policy_period: 0.5             # s of sim time between policy steps
    joint_range: 1.5708            # rad, targets are clipped to +/- this
