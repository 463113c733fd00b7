# PID gains of /joint_ctrl (and of the Gymnasium env, which shares the core).
# One value for all 11 joints or a list of 11, head to tail. Ranges: cobra_joint_ctrl.pid.GAIN_RANGES.
# Tuned on the model, lying on flat ground (a grid over kp, ki, kd): tests/test_step_response.py
# checks that a 0.4 rad step settles within 5 % without overshoot or sustained oscillation.
joint_ctrl:
  ros__parameters:
    kp: 100.0           # N·m/rad
    ki: 100.0           # N·m/(rad·s)
    kd: 2.0             # N·m·s/rad
    i_clamp: 3.0        # N·m
    effort_limit: 10.0  # N·m, the XH540-W270 class stall torque
    kb: 5.0             # 1/s, anti-windup back-calculation
    command_timeout: 0.2 # s of sim time: older targets are stale and the posture is held
