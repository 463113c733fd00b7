"""Local navigation for COBRA: the /local_nav runtime (the CPG of eqs. 1-2, the scripted
gaits, the gait library and the trained policies that drive it) and, in ``learning``, the
training envs and the learning code. The runtime imports nothing from ``learning``, no
Gymnasium and no Ray (test_runtime_imports.py); importing ``cobra_local_nav.learning``
registers the training envs (CobraCPG-v0, CobraAdaptive-v0) with Gymnasium."""
