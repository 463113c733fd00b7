"""Vectorized PID over all joints (ROS-free). The model for its edges is ros2_controllers.

For joint j, with error e = q_ref - q and measured joint velocity qd:

    u_raw = kp e + I + kd (qd_ref - qd)           # derivative on measurement: no kick
    u     = clip(u_raw, -u_max, u_max)            # effort clamp (N·m)
    I    += (ki e + kb (u - u_raw)) dt            # back-calculation anti-windup
    I     = clip(I, -i_clamp, i_clamp)            # integral clamp

``kb`` (1/s) bleeds the integral while the output saturates. Edge behaviour:
- a non-finite target holds that joint's last valid target (NaN means "no data");
- a non-finite measured velocity drops the derivative term for that joint;
- dt <= 0 (or non-finite) returns the previous command unchanged;
- arrays of the wrong size are refused with ValueError.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from pathlib import Path

import numba
import numpy as np
import yaml

# name -> (low, high): every gain is validated against its range, as ros2_controllers does.
GAIN_RANGES = {
    "kp": (0.0, 1000.0),       # N·m/rad
    "ki": (0.0, 1000.0),       # N·m/(rad·s)
    "kd": (0.0, 100.0),        # N·m·s/rad
    "i_clamp": (0.0, 100.0),   # N·m
    "effort_limit": (0.0, 100.0),  # N·m
    "kb": (0.0, 1000.0),       # 1/s
}


@dataclass
class PIDGains:
    kp: np.ndarray
    ki: np.ndarray
    kd: np.ndarray
    i_clamp: np.ndarray
    effort_limit: np.ndarray
    kb: np.ndarray

    @classmethod
    def create(cls, n: int, **values) -> "PIDGains":
        """Gains for ``n`` joints; each value is a scalar or a length-n sequence, validated."""
        missing = [f.name for f in fields(cls) if f.name not in values]
        if missing:
            raise ValueError(f"PID gains: missing {', '.join(missing)}")
        unknown = sorted(set(values) - set(GAIN_RANGES))
        if unknown:
            raise ValueError(f"PID gains: unknown {', '.join(unknown)}")
        return cls(**{name: check_gain(name, values[name], n) for name in GAIN_RANGES})


def check_gain(name: str, value, n: int) -> np.ndarray:
    """A gain as an (n,) float array, or ValueError naming ``name`` and what is wrong."""
    arr = np.asarray(value, dtype=float) if not isinstance(value, (str, bytes)) else None
    if arr is None or arr.ndim > 1 or (arr.ndim == 1 and arr.size != n):
        raise ValueError(f"{name}: expected a number or a list of {n} numbers, got {value!r}")
    arr = np.broadcast_to(arr, (n,)).copy()
    low, high = GAIN_RANGES[name]
    bad = ~np.isfinite(arr) | (arr < low) | (arr > high)
    if bad.any():
        where = "" if np.ndim(value) == 0 else f" at joint(s) {(np.flatnonzero(bad) + 1).tolist()}"
        raise ValueError(f"{name}: {value!r}{where} outside [{low}, {high}]")
    return arr


class JointPID:
    """PID for ``n`` joints at once; ``update`` is called once per control tick."""

    def __init__(self, n: int, gains: PIDGains):
        self.n = n
        self.gains = gains
        self._no_velocity = np.zeros(n)
        self.reset()

    def reset(self, positions: np.ndarray | None = None) -> None:
        """Clear the integrators; the held target becomes ``positions`` (or zeros)."""
        self.integral = np.zeros(self.n)
        self.command = np.zeros(self.n)
        self.target = np.zeros(self.n) if positions is None else self._check("positions", positions).copy()

    def set_gains(self, **values) -> None:
        """Replace some gains at run time; all are validated before any is applied."""
        checked = {k: check_gain(k, v, self.n) for k, v in values.items() if k in GAIN_RANGES}
        unknown = sorted(set(values) - set(GAIN_RANGES))
        if unknown:
            raise ValueError(f"unknown gain(s): {', '.join(unknown)}")
        for k, v in checked.items():
            setattr(self.gains, k, v)
        self.integral = np.clip(self.integral, -self.gains.i_clamp, self.gains.i_clamp)

    def _check(self, name: str, arr) -> np.ndarray:
        arr = np.asarray(arr, dtype=float)
        if arr.shape != (self.n,):
            raise ValueError(f"{name}: expected {self.n} values, got shape {arr.shape}")
        return arr

    def update(self, target, position, velocity, dt: float, target_velocity=None) -> np.ndarray:
        """One PID step; returns the effort command (N·m) for every joint."""
        target = self._check("target", target)
        position = self._check("position", position)
        velocity = self._check("velocity", velocity)
        if not (isinstance(dt, (int, float)) and math.isfinite(dt) and dt > 0):
            return self.command.copy()
        qd_ref = self._no_velocity if target_velocity is None else \
            self._check("target_velocity", target_velocity)
        g = self.gains
        pid_step(target, position, velocity, qd_ref, float(dt), g.kp, g.ki, g.kd, g.i_clamp,
                  g.effort_limit, g.kb, self.target, self.integral, self.command)
        return self.command.copy()


@numba.njit(cache=True, nogil=True)
def pid_step(target, position, velocity, qd_ref, dt, kp, ki, kd, i_clamp, u_max, kb,
             held, integral, command):
    """The update of the module docstring for every joint, in place (compiled: it runs every
    control tick, and numpy's per-call cost on 11-element arrays was 3x the arithmetic).
    JointPID.update is the checked entry; compiled callers (cobra_sim.tick_kernel) call this."""
    for j in range(target.shape[0]):
        if math.isfinite(target[j]):                 # NaN = no data: hold the last target
            held[j] = target[j]
        ref = qd_ref[j] if math.isfinite(qd_ref[j]) else 0.0
        damping = ref - velocity[j]
        if not math.isfinite(damping):               # no velocity data: no derivative term
            damping = 0.0
        error = held[j] - position[j]
        raw = kp[j] * error + integral[j] + kd[j] * damping
        u = min(max(raw, -u_max[j]), u_max[j])
        integral[j] = min(max(integral[j] + (ki[j] * error + kb[j] * (u - raw)) * dt,
                              -i_clamp[j]), i_clamp[j])
        if not math.isfinite(u):                     # a non-finite measurement: no command
            u = 0.0
            integral[j] = 0.0
        command[j] = u


def load_gains(n: int, path: str | Path | None = None, node: str = "joint_ctrl") -> PIDGains:
    """Gains from a ``ros__parameters`` YAML (default: this package's config/pid.yaml)."""
    if path is None:
        from cobra_common.share import share_file
        path = share_file("cobra_joint_ctrl", "config", "pid.yaml")
    try:
        data = yaml.safe_load(Path(path).read_text())
        params = data[node]["ros__parameters"]
    except (OSError, yaml.YAMLError) as exc:
        raise ValueError(f"{path}: cannot read PID gains ({exc})") from None
    except (KeyError, TypeError):
        raise ValueError(f"{path}: expected {node}: ros__parameters: {{kp, ki, ...}}") from None
    return PIDGains.create(n, **{k: params[k] for k in GAIN_RANGES if k in params})
