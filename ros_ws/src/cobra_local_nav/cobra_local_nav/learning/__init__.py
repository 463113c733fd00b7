"""Learning for /local_nav (ROS-free, torch): the training envs, SAC, the replay buffer,
rollout workers (in process or Ray actors) and the trainers behind scripts/train.py.

Importing it registers the training envs with Gymnasium: ``CobraCPG-v0`` (cpg_env.py: CPG
inputs as action, phase 1) and ``CobraAdaptive-v0`` (adaptive_env.py: a gait per joint,
phase 2)."""

import gymnasium as gym

if "CobraCPG-v0" not in gym.registry:
    gym.register(id="CobraCPG-v0", entry_point="cobra_local_nav.learning.cpg_env:make_cpg_env")
if "CobraAdaptive-v0" not in gym.registry:
    gym.register(id="CobraAdaptive-v0", entry_point="cobra_local_nav.learning.adaptive_env:make_adaptive_env")
