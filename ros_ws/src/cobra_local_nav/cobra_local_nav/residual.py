"""A residual gait: a steered scripted gait plus a learned correction (ROS-free, torch-free).

The action of a residual policy is a in [-1, 1]^7. The CPG inputs it stands for are

    p = base(s) + h * (x0 + lambda * a[:6])     the 6 wave parameters (gaits.FIELDS)
    c = (x0 + a[6]) * yaw_offset * sign         an offset on the yaw joints alone

where base(s) is the scripted gait steered toward the goal (policy_registry.SteeredPreset: the
preset's wave with the sign of omega chosen for the side the goal is on), h is each wave
field's half range, lambda = ``scale`` (one number, or one per wave field) and x0 = ``offset`` (0, or a per-terrain wave found by
learning.wave_search). The corrections of omega and delta, and the yaw
offset, are taken in the direction of travel (times sign = the sign of the base's omega), so
that "a little faster" or "turn into the goal" means the same whichever way the steering sends
the robot. At a = 0 the CPG inputs are exactly the base's: a residual actor whose mean layer
starts at zero starts as its teacher. The yaw-only offset is the lever that the wave action
cannot say (its one delta offsets yaw and pitch joints alike): README "Phase 1" measured that
a yaw offset of c x sign(omega) straightens sidewinding. The result is clipped to the CPG
input ranges of cpg.action_bounds (BRIEF's |delta| <= 0.1).

The policy sees the 21-D state and ``features()``: the base's direction sign and whether it
is moving (0 within the stop radius), the two things about the base that the state does not
hold. CobraCPG-v0 (``action="residual"``) and /local_nav (trained.GaitPolicy) both run this
class, so the gait trained is the gait run.
"""

from __future__ import annotations

import numpy as np

from cobra_common.contract import N_JOINTS
from cobra_local_nav.cpg import action_bounds
from cobra_local_nav.gaits import FIELDS, wave_inputs

RESIDUAL_DIM = len(FIELDS) + 1          # the 6 wave fields and the yaw offset
FEATURES = 2                            # direction sign, moving


class ResidualWave:
    def __init__(self, gait: str, scale: float = 0.25, yaw_offset: float = 0.1, n: int = N_JOINTS,
                 first_is_yaw: bool = True, offset=None):
        from cobra_local_nav.gaits import get_gait
        scales = np.asarray(scale, float) if isinstance(scale, (list, tuple, np.ndarray)) else None
        if scales is None and not (isinstance(scale, (int, float)) and not isinstance(scale, bool)):
            raise ValueError(f"residual scale: expected a number in [0, 1] or one per wave field, got {scale!r}")
        scales = np.full(len(FIELDS), float(scale)) if scales is None else scales
        if scales.shape != (len(FIELDS),) or not np.all((scales >= 0.0) & (scales <= 1.0)):
            raise ValueError(f"residual scale: expected a number in [0, 1] or {len(FIELDS)} of them "
                             f"({', '.join(FIELDS)}), got {scale!r}")
        if not (isinstance(yaw_offset, (int, float)) and 0.0 <= yaw_offset <= 0.1):
            raise ValueError(f"residual yaw_offset: expected a number in [0, 0.1] rad (BRIEF's delta range), "
                             f"got {yaw_offset!r}")
        if gait == "auto":
            raise ValueError("base_gait 'auto' is resolved by scripts/train.py (the best scripted gait on the "
                             "selection episodes); the env itself needs a gait name")
        self.gait_name = gait
        self.gait = get_gait(gait)                 # ValueError for an unknown preset
        self.scale, self.yaw_offset = scales, float(yaw_offset)      # lambda per wave field
        # a fixed correction found beforehand (learning.wave_search: x in the same units at
        # scale 1), under the learned one: the base becomes that terrain's wave
        self.offset = np.zeros(RESIDUAL_DIM) if offset is None else np.asarray(offset, float)
        if self.offset.shape != (RESIDUAL_DIM,) or not np.all(np.abs(self.offset) <= 1.0):
            raise ValueError(f"residual offset: expected {RESIDUAL_DIM} numbers in [-1, 1], got {offset!r}")
        self.n, self.first_is_yaw = n, first_is_yaw
        lo = np.array([a for a, _ in FIELDS.values()])
        hi = np.array([b for _, b in FIELDS.values()])
        self.field_lo, self.field_hi, self.half = lo, hi, (hi - lo) / 2
        self.omega_k, self.delta_k = list(FIELDS).index("omega"), list(FIELDS).index("delta")
        self.full_lo, self.full_hi = action_bounds(n)
        self.yaw = (np.arange(n) % 2 == 0) == first_is_yaw
        self.reset()

    def reset(self) -> None:
        """A new episode: the steering's evidence of which omega goes left starts afresh."""
        from cobra_local_nav.policy_registry import SteeredPreset
        self.steer = SteeredPreset(self.gait_name, self.n, self.first_is_yaw)
        self.sign, self.moving = 1.0 if self.gait.omega >= 0 else -1.0, 1.0

    def base(self, x: float, y: float, yaw: float, goal_x: float, goal_y: float, evidence: bool = True) -> np.ndarray:
        """The steered gait's 6 wave parameters for this pose and goal (one policy step: call
        it once per step, as it updates the steering's evidence; ``evidence=False`` where this
        gait did not drive the body over the last step: SteeredPreset.act)."""
        d = self.steer.act(x, y, yaw, goal_x, goal_y, evidence)
        self.moving = float(d.R.any())
        omega = float(d.omega[0])
        if self.moving:
            self.sign = 1.0 if omega >= 0 else -1.0
        return self.gait.wave(omega, self.moving)

    def features(self) -> np.ndarray:
        """What the policy sees of the base beside the state: (sign, moving), float32."""
        return np.array([self.sign, self.moving], np.float32)

    def inputs(self, base: np.ndarray, a: np.ndarray):
        """(R, omega, theta, delta) of the CPG for the base's wave and the residual ``a``."""
        a = np.clip(np.asarray(a, float), -1.0, 1.0)
        if a.shape != (RESIDUAL_DIM,):
            raise ValueError(f"residual action: expected {RESIDUAL_DIM} values, got shape {a.shape}")
        step = self.half * (self.offset[:-1] + self.scale * a[:-1])
        step[[self.omega_k, self.delta_k]] *= self.sign          # in the direction of travel
        p = np.clip(base + step, self.field_lo, self.field_hi)
        R, omega, theta, delta = wave_inputs(*p, n=self.n, first_is_yaw=self.first_is_yaw)
        yaw_off = (self.offset[-1] + a[-1]) * self.yaw_offset * self.sign
        delta = delta + np.where(self.yaw, yaw_off, 0.0)
        n = self.n
        R, omega = np.clip(R, self.full_lo[:n], self.full_hi[:n]), np.clip(omega, self.full_lo[n:2 * n], self.full_hi[n:2 * n])
        delta = np.clip(delta, self.full_lo[3 * n - 1:], self.full_hi[3 * n - 1:])
        return R, omega, theta, delta

    def step(self, x, y, yaw, goal_x, goal_y, a):
        """base then inputs: the CPG inputs of one policy step."""
        return self.inputs(self.base(x, y, yaw, goal_x, goal_y), a)
