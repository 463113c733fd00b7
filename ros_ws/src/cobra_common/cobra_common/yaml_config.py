"""Config files: read with yaml.safe_load, checked against a JSON Schema (jsonschema, pinned).

Every data file of the project (worlds.yaml, gaits.yaml, the training configs) is checked when
it is read: a key the schema does not know is an error that names the key and where it is
("worlds.yaml: terrains.T1: unknown key 'frction'"), as are a missing key, a wrong type and a
value out of its range. The node parameter files (``ros__parameters``) are checked by the
nodes themselves (cobra_common.spin_ros: an unknown parameter name stops the node).
"""

from __future__ import annotations

import re
from pathlib import Path

import yaml


class ConfigError(ValueError):
    """A config file that cannot be used; the message names the file, the key and the reason."""


def number(lo: float | None = None, hi: float | None = None, exclusive_lo: bool = False) -> dict:
    s: dict = {"type": "number"}
    if lo is not None:
        s["exclusiveMinimum" if exclusive_lo else "minimum"] = lo
    if hi is not None:
        s["maximum"] = hi
    return s


def integer(lo: int | None = None, hi: int | None = None) -> dict:
    s: dict = {"type": "integer"}
    if lo is not None:
        s["minimum"] = lo
    if hi is not None:
        s["maximum"] = hi
    return s


def record(required: dict, optional: dict | None = None) -> dict:
    """An object with exactly these keys (``optional`` ones may be left out)."""
    return {"type": "object", "additionalProperties": False, "required": list(required),
            "properties": {**required, **(optional or {})}}


def mapping_of(schema: dict) -> dict:
    """An object of any keys, each value ``schema`` (e.g. terrain name -> terrain)."""
    return {"type": "object", "additionalProperties": schema}


def check(data, schema: dict, source: str):
    """``data`` if it fits ``schema``; ConfigError naming the first problem otherwise."""
    try:
        import jsonschema
    except ImportError:
        raise ConfigError("jsonschema is missing: python3 scripts/test.py or run_stack.py installs the pinned "
                          "requirements (or: pip install -r requirements.txt)") from None
    errors = sorted(jsonschema.Draft202012Validator(schema).iter_errors(data), key=lambda e: list(e.absolute_path))
    if not errors:
        return data
    e = errors[0]
    where = ".".join(str(p) for p in e.absolute_path) or "top level"
    if e.validator == "additionalProperties":
        keys = re.findall(r"'([^']+)'", e.message.split("(", 1)[-1])
        why = f"unknown key{'s' if len(keys) > 1 else ''} {', '.join(repr(k) for k in keys)}"
    elif e.validator == "required":
        why = f"missing key {e.message.split(' ', 1)[0]}"
    else:
        why = e.message
    raise ConfigError(f"{source}: {where}: {why}")


def load(path: str | Path, schema: dict):
    """A YAML file read with safe_load and checked against ``schema``."""
    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text())
    except OSError as exc:
        raise ConfigError(f"{path}: cannot read it ({exc.strerror})") from None
    except yaml.YAMLError as exc:
        raise ConfigError(f"{path}: not valid YAML ({exc})") from None
    return check(data, schema, path.name)
