"""The gait presets (paper Fig. 2: the scripted gaits) as CPG inputs, loaded from config/gaits.yaml
(steered toward a waypoint they are the ``scripted_<gait>`` policies: policy_registry.SteeredPreset)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from cobra_common.contract import N_JOINTS
from cobra_local_nav.resources import config_path

FIELDS = {"R_yaw": (0.0, 1.5), "R_pitch": (0.0, 1.5), "kappa": (-math.pi, math.pi),
          "psi": (-math.pi, math.pi), "omega": (-5.0, 5.0), "delta": (-0.1, 0.1)}


def wave_inputs(R_yaw, R_pitch, kappa, psi, omega, delta, n: int = N_JOINTS, first_is_yaw: bool = True):
    """The CPG inputs (R, omega, theta, delta) of a travelling wave (config/gaits.yaml's
    header): amplitudes per joint kind, lags theta_j = kappa -/+ psi, one omega and delta."""
    yaw = (np.arange(n) % 2 == 0) == first_is_yaw
    R = np.where(yaw, R_yaw, R_pitch)
    theta = np.where(yaw[:-1], kappa - psi, kappa + psi)
    theta = (theta + np.pi) % (2 * np.pi) - np.pi          # a lag is defined modulo 2 pi (eq. 2)
    return R, np.full(n, float(omega)), theta, np.full(n, float(delta))


@dataclass(frozen=True)
class Gait:
    name: str
    description: str
    R_yaw: float
    R_pitch: float
    kappa: float
    psi: float
    omega: float
    delta: float
    travel: str = "lateral"          # which way the gait moves the body: "lateral" (sideways) or "axial"

    def cpg_inputs(self, n: int = N_JOINTS, first_is_yaw: bool = True):
        """(R, omega, theta, delta) for an n-channel CPG (see config/gaits.yaml)."""
        return wave_inputs(self.R_yaw, self.R_pitch, self.kappa, self.psi, self.omega, self.delta, n, first_is_yaw)

    def wave(self, omega: float, moving: float = 1.0) -> np.ndarray:
        """The 6 wave parameters (FIELDS' order) with this omega (the steering's sign), the
        amplitudes times ``moving`` (0 stops the gait)."""
        return np.array([moving * self.R_yaw, moving * self.R_pitch, self.kappa, self.psi, omega, self.delta])

    def action(self, n: int = N_JOINTS) -> np.ndarray:
        """The same inputs as one CobraCPG-v0 action vector [R, omega, theta, delta]."""
        return np.concatenate(self.cpg_inputs(n))


def _gaits_schema() -> dict:
    from cobra_common.yaml_config import mapping_of, number, record
    gait = record({"description": {"type": "string"}, "R_yaw": number(0.0, 1.5708), "R_pitch": number(0.0, 1.5708),
                   "kappa": number(), "psi": number(), "omega": number(-50.0, 50.0), "delta": number(-1.5708, 1.5708)},
                  {"travel": {"enum": ["lateral", "axial"]}})
    return record({"cpg": record({"a": number(0.0, exclusive_lo=True), "mu": number(0.0, exclusive_lo=True)}),
                   "gaits": mapping_of(gait)})


@lru_cache(maxsize=1)
def _load() -> dict:
    """gaits.yaml, checked against its schema (unknown keys, types and ranges: ConfigError)."""
    from cobra_common.yaml_config import load
    return load(config_path("gaits.yaml"), _gaits_schema())


def cpg_config() -> dict:
    return dict(_load()["cpg"])


def gait_names() -> list[str]:
    return list(_load()["gaits"])


def get_gait(name: str) -> Gait:
    gaits = _load()["gaits"]
    if name not in gaits:
        raise ValueError(f"gait: unknown preset {name!r}; choose one of {list(gaits)}")
    spec = gaits[name]
    values = {}
    for field, (low, high) in FIELDS.items():
        value = spec.get(field)
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not low <= value <= high:
            raise ValueError(f"gaits.{name}.{field}: expected a number in [{low}, {high}], got {value!r}")
        values[field] = float(value)
    return Gait(name=name, description=str(spec.get("description", "")), travel=spec.get("travel", "lateral"), **values)
