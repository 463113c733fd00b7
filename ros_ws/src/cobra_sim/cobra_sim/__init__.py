"""COBRA simulation core: model (MjSpec), worlds, tactile skin and the CobraTerrain-v0 env.

Importing the package registers ``CobraTerrain-v0`` with Gymnasium.
"""

import gymnasium as gym

if "CobraTerrain-v0" not in gym.registry:
    gym.register(id="CobraTerrain-v0", entry_point="cobra_sim.env:CobraTerrainEnv")
if "CobraJoint-v0" not in gym.registry:
    gym.register(id="CobraJoint-v0", entry_point="cobra_sim.env:make_joint_env")
