"""Learning for /local_nav (ROS-free, torch): SAC, the replay buffer, rollout workers (in
process or Ray actors), the trainers behind scripts/train.py, and policy files."""
