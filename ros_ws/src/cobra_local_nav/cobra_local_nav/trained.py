"""The trained policies behind /local_nav's ``policy`` parameter (ROS-free), loaded from the
shipped policies folder (cobra_local_nav.library.policies_dir):

- ``M1``..``M6``, ``cpg``, ``dr``: a gait actor on the 21-D state (one CPG);
- ``tac``: a gait actor on the state plus the last taxel frames;
- ``adaptive`` (decSAC) and ``sac`` (centralized): the tactile Adaptors choosing, per joint,
  one of the six gaits of the library in their manifest (M1..M6, or the new library), whose
  CPGs all run (cpg.CPGBank);
- ``rj``: the joint targets themselves, every 0.1 s (no CPG).

Each is asked once per policy step with a ``NavObservation`` and answers a policy_registry.Decision.
The state is built exactly as in training (cobra_sim.mdp.robot_state): joint positions, the
head IMU's orientation, the robot frame (/odom) and the waypoint as the goal. The goal's
height is taken as the robot's (/waypoint carries the planner's 2-D point); in training it
was the ground's height at the goal, a few centimetres off on the curriculum terrains.
A waypoint farther than the policy's training goals (its env's ``goal_distance`` maximum,
4 m) is shown at that distance on the same bearing (``goal_horizon``, NavObservation.within):
the planner's waypoints lie up to 8 m apart, and shown as they were, the learned policies
crossed no cave in 900 s (results/REPORT.md at cf36188; README "Evaluation").
"""

from __future__ import annotations

import numpy as np
import torch

from cobra_common.contract import N_JOINTS
from cobra_local_nav.cpg import PHASES
from cobra_local_nav.policy_files import PolicyFileError, check_shapes, load_policy
from cobra_local_nav.library import LIBRARY, GaitActor, GaitLibrary, adaptor_library, policies_dir
from cobra_local_nav.observation import N_TAXELS, NavObservation  # noqa: F401  (re-exported)
from cobra_sim import mdp


def goal_horizon(manifest: dict) -> float:
    """The farthest goal the policy was trained on (m): its env's goal_distance maximum, or
    CobraTerrainEnv's default when the training config left it alone."""
    return float(manifest.get("env", {}).get("kwargs", {}).get("goal_distance", mdp.GOAL_DISTANCE)[1])


def _decision(parts, rows, selection):
    from cobra_local_nav.policy_registry import Decision
    R, omega, theta, delta = (np.atleast_2d(p) for p in parts)
    return Decision(R, omega, theta, delta, np.asarray(selection, np.uint8), rows=np.asarray(rows, np.int64))


class GaitPolicy:
    """M_i, cpg, dr, tac: one gait actor; ``gait_selection`` is the library index (M_i) or 0."""

    def __init__(self, name: str, n: int = N_JOINTS):
        self.actor = GaitActor(policies_dir() / name, n, kinds=("gait", "baseline"))
        self.n = n
        kwargs = self.actor.manifest.get("env", {}).get("kwargs", {})
        self.tactile_frames = 0
        if kwargs.get("tactile"):                       # tac: the state plus the last frames (50 Hz)
            self.tactile_frames = (self.actor.obs_dim - mdp.STATE_DIM) // N_TAXELS
        self.index = LIBRARY.index(name) if name in LIBRARY else 0
        self.touch = self.tactile_frames > 0
        self.horizon = goal_horizon(self.actor.manifest)

    def decide(self, obs: NavObservation):
        obs = obs.within(self.horizon)
        x = obs.state()
        if self.tactile_frames:
            x = np.concatenate([x, obs.taxels(self.tactile_frames, 1).ravel()])
        pose = (obs.x, obs.y, obs.yaw, obs.goal_x, obs.goal_y)       # a residual gait's base steers by it
        return _decision(self.actor.inputs(x, pose), np.zeros(self.n), np.full(self.n, self.index))


class AdaptivePolicy:
    """The gait library of the manifest and the Adaptors' choice per joint (most likely gait)."""

    def __init__(self, name: str, n: int = N_JOINTS):
        from cobra_local_nav.networks import ADAPTOR_ARCHS, adaptor_net
        from cobra_sim.params import load_robot_params
        from cobra_sim.tactile import TaxelLayout
        folder = policies_dir() / name
        tensors, manifest = load_policy(folder, {"kind": "adaptors"})
        self.library = adaptor_library(manifest, n)
        self.gaits = GaitLibrary(self.library)            # the env's core: steering evidence from who drove
        kwargs = manifest.get("env", {}).get("kwargs", {})
        rate, seconds = float(kwargs.get("history_rate", 10.0)), float(kwargs.get("history_time", 1.0))
        self.frames, self.every = int(round(seconds * rate)), int(round(50.0 / rate))
        arch = manifest.get("actor", {}).get("arch")
        if arch not in ADAPTOR_ARCHS:
            raise PolicyFileError(f"policy {name!r}: manifest actor {manifest.get('actor')!r} is not an Adaptor")
        layout = TaxelLayout.from_params(load_robot_params())
        self.link_forces = None
        if kwargs.get("tactile_force"):                   # the links' resultant contact forces too
            from cobra_local_nav.contact import LinkForces
            self.link_forces = LinkForces(layout.ring, layout.link, n + 1)
        reach = manifest["actor"].get("reach", 0)       # decSAC: the links a joint reads beyond its two
        try:
            self.net = adaptor_net(arch, self.frames, N_TAXELS, n, len(self.library), layout.link,
                                   force=self.link_forces is not None, reach=reach)
        except ValueError as e:
            raise PolicyFileError(f"policy {name!r}: manifest actor {manifest['actor']!r}: {e}") from None
        check_shapes(self.net, tensors, name)
        self.net.load_state_dict(tensors)
        self.net.eval()
        self.n = n
        self.touch = True
        self.horizon = goal_horizon(manifest)
        self.phase = str(kwargs.get("phase", "independent"))      # the CPG bank it was trained with
        if self.phase not in PHASES:
            raise PolicyFileError(f"policy {name!r}: manifest env phase {self.phase!r} is not one of {list(PHASES)}")

    def decide(self, obs: NavObservation):
        obs = obs.within(self.horizon)
        state = obs.state()
        pose = (obs.x, obs.y, obs.yaw, obs.goal_x, obs.goal_y)
        stacked = self.gaits.inputs(state, pose)
        choice = self.choose(obs, state)
        self.gaits.followed(choice)
        return _decision(stacked, choice, choice)

    def choose(self, obs: NavObservation, state: np.ndarray) -> np.ndarray:
        """(n,) the library gait of each joint: the Adaptors' most likely one."""
        parts = [state, obs.taxels(self.frames, self.every).ravel()]
        if self.link_forces is not None:                  # as CobraAdaptive-v0's tactile_force: after the taxels
            parts.append(obs.link_forces(self.frames, self.every, self.link_forces).ravel())
        flat = np.concatenate(parts).astype(np.float32)
        with torch.no_grad():
            return self.net(torch.from_numpy(flat)[None])[0].argmax(-1).numpy()


class JointTargetsPolicy:
    """rj: the 11 joint targets straight from the actor on the 21-D state (no CPG), every
    ``period`` s (its training env's policy_dt, 0.1 s), scaled onto +/- the joint range."""

    def __init__(self, name: str, n: int = N_JOINTS):
        from cobra_local_nav.networks import SquashedGaussianActor, scale_action
        from cobra_sim.params import load_robot_params
        tensors, manifest = load_policy(policies_dir() / name, {"kind": "baseline"})
        if manifest.get("env", {}).get("id") != "CobraJoint-v0" or manifest["act_dim"] != n \
                or manifest["obs_dim"] != mdp.STATE_DIM:
            raise PolicyFileError(f"policy {name!r}: not a joint-target actor ({mdp.STATE_DIM}-D state -> "
                                  f"{n} targets on CobraJoint-v0); its manifest says {manifest.get('env', {}).get('id')!r}, "
                                  f"{manifest['obs_dim']} -> {manifest['act_dim']}")
        self.actor = SquashedGaussianActor(mdp.STATE_DIM, n, tuple(manifest["hidden"]))
        check_shapes(self.actor, tensors, name)
        self.actor.load_state_dict(tensors)
        self.actor.eval()
        self.period = float(manifest["env"].get("kwargs", {}).get("policy_dt", 0.1))
        limit = float(load_robot_params().robot["joint_range"])
        self.low, self.high, self.scale = np.full(n, -limit), np.full(n, limit), scale_action
        self.n, self.touch = n, False
        self.horizon = goal_horizon(manifest)

    def decide(self, obs: NavObservation):
        from cobra_local_nav.policy_registry import Decision
        state = obs.within(self.horizon).state()
        with torch.no_grad():
            a, _ = self.actor(torch.as_tensor(state, dtype=torch.float32)[None], deterministic=True)
        zeros = np.zeros(self.n)
        return Decision(zeros, zeros, np.zeros(self.n - 1), zeros, np.zeros(self.n, np.uint8),
                        targets=self.scale(a[0].numpy().astype(float), self.low, self.high))


def make_trained(name: str, n: int = N_JOINTS):
    """The trained policy ``name``; PolicyFileError (a ValueError) says what is missing or wrong."""
    if name in ("adaptive", "sac"):
        return AdaptivePolicy(name, n)
    if name == "rj":
        return JointTargetsPolicy(name, n)
    return GaitPolicy(name, n)
