# /local_nav node parameters (ranges: the ParameterDescriptors in cobra_local_nav/local_nav_node.py).
local_nav:
  ros__parameters:
    policy: sac                    # the centralized tactile Adaptor: the method that crosses the caves best (results/adaptors_patch4/README.md, "In the caves"); decSAC ("adaptive") arrives in every cave too, at 1.05x its time
    policy_period: 0.5             # s of sim time between policy steps
    joint_range: 1.5708            # rad, targets are clipped to +/- this
