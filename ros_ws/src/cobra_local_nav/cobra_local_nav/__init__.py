"""Local navigation for COBRA: CPG (eqs. 1-2), scripted gaits and the CobraCPG-v0 env."""

import gymnasium as gym

if "CobraCPG-v0" not in gym.registry:
    gym.register(id="CobraCPG-v0", entry_point="cobra_local_nav.cpg_env:make_cpg_env")
if "CobraAdaptive-v0" not in gym.registry:
    gym.register(id="CobraAdaptive-v0", entry_point="cobra_local_nav.adaptive_env:make_adaptive_env")
