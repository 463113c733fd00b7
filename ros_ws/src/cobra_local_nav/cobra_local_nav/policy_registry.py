"""The registry of /local_nav's ``policy`` parameter (ROS-free): each name, and the policy it
makes (``make_policy``). Words used apart: a *gait preset* is one of config/gaits.yaml's waves
(cobra_local_nav.gaits); ``SteeredPreset`` steers one toward the waypoint, and that is the
``scripted_<gait>`` policy; open_loop.py runs a preset unsteered; the *trained* policies are
cobra_local_nav.trained, their files policy_files.py, the shipped ones the policies/ folder.

A policy is asked once per policy step (0.5 s) for the CPG inputs and the gait each joint
follows, given the robot's pose and the waypoint. Names (BRIEF §3):
- ``scripted_<gait>`` for the four gaits of config/gaits.yaml: the preset, steered toward the
  waypoint (``SteeredPreset``);
- ``adaptive`` (gait library + tactile Adaptors, decSAC; BRIEF's default, not yet config/local_nav.yaml's),
  ``sac`` (one centralized Adaptor reading the whole skin, over the new library; the stack's
  default), ``cpg``, ``dr``, ``tac``, the library's gaits ``M1``..``M6``, ``residual_T1`` (a
  residual correction of steered sidewinding, trained on T1: docs/residual_gaits.md),
  ``residual_T3`` (the same recipe trained on T3's slope, before T3's
  redesign), ``residual_T2``, ``residual_T4`` and ``residual_T6`` (residual_T1 fine-tuned on
  T2, T4 and T6, anchored at its start) and ``wave_T3``, ``wave_T5`` (steered lateral rolling
  with the wave a CMA-ES search found on T3, T5; no network), ``sidewave_T3`` (steered sidewinding
  with the wave a CMA-ES search with its lags held found on T3), ``residual_sidewave_T3`` (the
  residual recipe over sidewave_T3, trained on T3), ``residual_T6_offset_T1`` (residual_T6's actor
  over the base offset a CMA-ES search found under it on T1): the trained policies
  (cobra_local_nav.trained), loaded
  from the shipped policies folder. A missing, corrupt or mismatched file is refused with the
  reason (and /local_nav keeps its running policy). ``rj`` answers joint targets (no CPG)
  every 0.1 s, its own policy step (a policy's ``period``, where it has one).
Every policy answers ``decide(NavObservation)``; the scripted ones read only the pose.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cobra_common.contract import N_JOINTS
from cobra_local_nav.gaits import gait_names, get_gait

TRAINED = ("adaptive", "sac", "cpg", "dr", "rj", "tac", "M1", "M2", "M3", "M4", "M5", "M6", "residual_T1",
           "residual_T2", "residual_T3", "residual_T4", "residual_T6", "wave_T3", "wave_T5", "sidewave_T3",
           "residual_sidewave_T3", "residual_T6_offset_T1")


class PolicyError(ValueError):
    """A policy name or file that cannot be used; the message says why."""


def policy_names() -> list[str]:
    return [f"scripted_{g}" for g in gait_names()] + list(TRAINED)


@dataclass
class Decision:
    """CPG inputs of one or more gaits: R, omega, delta (n,) or (m, n), theta (n-1,) or (m, n-1);
    joint j follows channel j of gait ``rows[j]`` (default: gait 0)."""
    R: np.ndarray
    omega: np.ndarray
    theta: np.ndarray
    delta: np.ndarray
    gait_selection: np.ndarray     # (n,) uint8: the gait each joint follows (published as is)
    rows: np.ndarray | None = None
    targets: np.ndarray | None = None   # (n,) rad: joint targets held until the next step, in
                                        # place of the CPG (rj); the CPG inputs are then unused


class SteeredPreset:
    """A gait preset steered toward the waypoint by choosing which side to travel (the
    ``scripted_<gait>`` policy).

    The four gaits move the robot mostly sideways, to the left or the right of the body axis
    depending on the sign of omega. Each step the policy sends the robot toward the side the
    waypoint is on (bearing beta in the robot frame: left when sin(beta) > 0). Which sign of
    omega goes left is learnt from the robot's own motion: after every step the lateral part
    of the displacement, in the robot frame of the step's start, is added to the evidence
    (times the sign that was sent), and the sign that has moved the robot left more, summed
    over the run, is taken. (A decision from the last step alone was wrong about 30 % of the
    time: one step's lateral motion is small and noisy.) Within ``stop_radius`` of the
    waypoint the amplitudes drop to zero.
    """

    def __init__(self, gait: str, n: int = N_JOINTS, first_is_yaw: bool = True, stop_radius: float = 0.3):
        self.gait = get_gait(gait)
        self.R, omega, self.theta, self.delta = self.gait.cpg_inputs(n, first_is_yaw)
        self.speed = abs(float(omega[0]))
        self.n = n
        self.stop_radius = stop_radius
        self.selection = np.full(n, gait_names().index(gait), dtype=np.uint8)
        # evidence > 0: omega > 0 goes left; a first guess of +1 mm, corrected online
        self.evidence = 1e-3 if omega[0] >= 0 else -1e-3
        self._last = None                                    # (x, y, yaw, omega sign) of the last step

    def decide(self, obs) -> Decision:
        return self.act(obs.x, obs.y, obs.yaw, obs.goal_x, obs.goal_y)

    @property
    def left_sign(self) -> float:
        return 1.0 if self.evidence >= 0 else -1.0

    def act(self, x: float, y: float, yaw: float, goal_x: float, goal_y: float, evidence: bool = True) -> Decision:
        """The decision for this pose; ``evidence=False``: the body did not follow this gait over
        the last step (another gait of a library drove it), so its motion says nothing about
        which omega goes left and is not added."""
        axial = self.gait.travel == "axial"
        if self._last is not None and evidence:
            lx, ly, lyaw, sign = self._last
            c, s = math.cos(lyaw), math.sin(lyaw)
            moved = c * (x - lx) + s * (y - ly) if axial else -s * (x - lx) + c * (y - ly)
            self.evidence += sign * moved
        dx, dy = goal_x - x, goal_y - y
        beta = math.atan2(dy, dx) - yaw
        if axial:                  # "left" is then "ahead": the goal's side along the body axis
            beta += math.pi / 2
        if math.hypot(dx, dy) < self.stop_radius:
            self._last = None
            return Decision(np.zeros(self.n), np.zeros(self.n), self.theta, self.delta, self.selection)
        sign = self.left_sign if math.sin(beta) > 0 else -self.left_sign
        self._last = (x, y, yaw, sign)
        return Decision(self.R, np.full(self.n, sign * self.speed), self.theta, self.delta, self.selection)


def make_policy(name: str, n: int = N_JOINTS, first_is_yaw: bool = True):
    """The policy called ``name``, or PolicyError saying why it cannot be used."""
    if not isinstance(name, str) or name not in policy_names():
        raise PolicyError(f"unknown policy {name!r}; choose one of {policy_names()}")
    if name in TRAINED:
        from cobra_local_nav.trained import make_trained
        try:
            return make_trained(name, n)
        except ValueError as exc:             # PolicyFileError and bad shapes alike
            raise PolicyError(str(exc)) from None
    return SteeredPreset(name.removeprefix("scripted_"), n, first_is_yaw)
