"""COBRA simulation core: model (MjSpec), worlds, tactile skin and the CobraTerrain-v0 env.

Importing ``cobra_sim.env`` registers ``CobraTerrain-v0`` and ``CobraJoint-v0`` with
Gymnasium; the package itself imports neither Gymnasium nor MuJoCo, so that the /local_nav
runtime can use its pure parts (mdp, worlds, params).
"""
