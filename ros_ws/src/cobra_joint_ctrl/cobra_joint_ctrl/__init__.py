"""Joint-level control for COBRA: a vectorized PID (ROS-free core) and its node."""

from cobra_joint_ctrl.pid import JointPID, PIDGains, load_gains

__all__ = ["JointPID", "PIDGains", "load_gains"]
