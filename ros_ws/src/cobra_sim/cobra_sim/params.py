"""Robot parameters: load config/robot.yaml and validate every field.

Each field is declared once in ``SCHEMA`` with its type and allowed range. A missing,
mistyped or out-of-range value raises :class:`ParamError` naming the field, e.g.
``robot.torque_limit: 250.0 is outside [0.1, 100.0]``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from cobra_common.contract import robot_yaml


class ParamError(ValueError):
    """A parameter file or value is wrong; the message names the field."""


# section -> field -> (type, low, high). Lists are given as ("vec3", low, high).
SCHEMA: dict[str, dict[str, tuple]] = {
    "robot": {
        "n_links": (int, 3, 64),
        "length": (float, 0.2, 10.0),
        "link_radius": (float, 0.005, 0.5),
        "head_mass": (float, 0.01, 100.0),
        "module_mass": (float, 0.01, 100.0),
        "tail_mass": (float, 0.01, 100.0),
        "first_joint_axis": (str, ("yaw", "pitch"), None),
        "joint_range": (float, 0.05, math.pi),
        "torque_limit": (float, 0.1, 100.0),
        "no_load_speed": (float, 0.1, 100.0),
        "joint_damping": (float, 0.0, 100.0),
        "joint_frictionloss": (float, 0.0, 10.0),
        "armature": (float, 0.0, 10.0),
        "shell_friction": (float, 0.0, 5.0),
        "imu_site": ("vec3", -1.0, 1.0),
    },
    "tactile": {
        "n_taxels": (int, 0, 10000),
        "taxels_per_ring": (int, 1, 64),
        "spread_sigma": (float, 1e-4, 1.0),
    },
    "simulation": {
        "physics_dt": (float, 1e-4, 0.02),
        "control_rate": (float, 1.0, 1000.0),
        "tactile_rate": (float, 0.1, 1000.0),
        "max_qacc": (float, 10.0, 1e9),
    },
}


def check_value(name: str, value: Any, spec: tuple) -> Any:
    """Return ``value`` converted to the spec's type, or raise ParamError naming ``name``."""
    kind, low, high = spec
    if kind is str:
        if not isinstance(value, str) or value not in low:
            raise ParamError(f"{name}: {value!r} is not one of {list(low)}")
        return value
    if kind == "vec3":
        if not isinstance(value, (list, tuple)) or len(value) != 3:
            raise ParamError(f"{name}: expected a list of 3 numbers, got {value!r}")
        return [check_value(f"{name}[{i}]", v, (float, low, high)) for i, v in enumerate(value)]
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ParamError(f"{name}: expected a number, got {type(value).__name__} {value!r}")
    if kind is int and (not float(value).is_integer()):
        raise ParamError(f"{name}: expected an integer, got {value!r}")
    value = kind(value)
    if not math.isfinite(value) or not (low <= value <= high):
        raise ParamError(f"{name}: {value!r} is outside [{low}, {high}]")
    return value


@dataclass(frozen=True)
class RobotParams:
    """Validated robot parameters; ``raw`` keeps the checked sections as dicts."""

    robot: dict
    tactile: dict
    simulation: dict
    source: str = "<dict>"

    # Derived quantities used throughout the core.
    @property
    def n_joints(self) -> int:
        return self.robot["n_links"] - 1

    @property
    def link_length(self) -> float:
        return self.robot["length"] / self.robot["n_links"]

    @property
    def substeps(self) -> int:
        """Physics steps per control tick."""
        return int(round(1.0 / (self.simulation["control_rate"] * self.simulation["physics_dt"])))

    @property
    def control_dt(self) -> float:
        return self.substeps * self.simulation["physics_dt"]

    def joint_is_yaw(self) -> list[bool]:
        first_yaw = self.robot["first_joint_axis"] == "yaw"
        return [(j % 2 == 0) == first_yaw for j in range(self.n_joints)]

    def link_masses(self) -> list[float]:
        r = self.robot
        return [r["head_mass"]] + [r["module_mass"]] * (r["n_links"] - 2) + [r["tail_mass"]]

    def with_overrides(self, **sections: dict) -> "RobotParams":
        """A copy with some fields replaced, validated again (e.g. n_taxels for the benchmark)."""
        data = {s: dict(getattr(self, s)) for s in SCHEMA}
        for section, fields in sections.items():
            data.setdefault(section, {}).update(fields)
        return params_from_dict(data, source=f"{self.source} (overridden)")


def params_from_dict(data: Any, source: str = "<dict>") -> RobotParams:
    if not isinstance(data, dict):
        raise ParamError(f"{source}: expected a mapping with sections {list(SCHEMA)}")
    checked: dict[str, dict] = {}
    for section, fields in SCHEMA.items():
        given = data.get(section)
        if not isinstance(given, dict):
            raise ParamError(f"{source}: missing section '{section}'")
        unknown = sorted(set(given) - set(fields))
        if unknown:
            raise ParamError(f"{source}: unknown field(s) {section}.{', '.join(unknown)}")
        checked[section] = {}
        for field, spec in fields.items():
            if field not in given:
                raise ParamError(f"{source}: missing field {section}.{field}")
            checked[section][field] = check_value(f"{section}.{field}", given[field], spec)
    params = RobotParams(**checked, source=source)
    _check_consistency(params)
    return params


def _check_consistency(p: RobotParams) -> None:
    if 2 * p.robot["link_radius"] > p.link_length:
        raise ParamError(
            f"robot.link_radius: {p.robot['link_radius']} is more than half the link length "
            f"{p.link_length:.4f} (length / n_links)")
    ratio = 1.0 / (p.simulation["control_rate"] * p.simulation["physics_dt"])
    if abs(ratio - round(ratio)) > 1e-6 or round(ratio) < 1:
        raise ParamError(
            f"simulation.control_rate: 1/(control_rate*physics_dt) = {ratio:.4f} must be a whole "
            "number of physics steps")
    if p.simulation["tactile_rate"] > p.simulation["control_rate"]:
        raise ParamError("simulation.tactile_rate: must not exceed simulation.control_rate")


def load_robot_params(path: str | Path | None = None) -> RobotParams:
    """Load and validate a robot YAML file (default: the model's, cobra_common's config/robot.yaml)."""
    path = Path(path) if path is not None else robot_yaml()
    try:
        data = yaml.safe_load(Path(path).read_text())
    except FileNotFoundError:
        raise ParamError(f"{path}: robot parameter file not found") from None
    except yaml.YAMLError as exc:
        raise ParamError(f"{path}: not valid YAML ({exc})") from None
    return params_from_dict(data, source=str(path))
