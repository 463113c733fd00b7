"""Policy files: weights in safetensors (no pickle, so loading never runs code) next to a
JSON manifest. A folder holds ``weights.safetensors`` and ``manifest.json``:

    name, kind, terrains, steps, seed, commit, date, final_eval_return,
    obs_dim, act_dim, hidden, sha256 (of the weights file), and anything the trainer adds.

``load_policy`` refuses, with a PolicyFileError that says why, a folder without either file,
a manifest with missing keys, weights whose checksum differs from the manifest's (a corrupt
or swapped file), or tensors whose shapes do not match the manifest's network.
"""

from __future__ import annotations

import datetime as dt
import hashlib
import json
import os
import subprocess
from pathlib import Path

import torch
from safetensors import SafetensorError
from safetensors.torch import load_file, save_file

REQUIRED = ("name", "kind", "terrains", "steps", "seed", "commit", "date", "final_eval_return",
            "obs_dim", "act_dim", "hidden", "sha256")


class PolicyFileError(ValueError):
    pass


def git_commit(cwd: Path | None = None) -> str:
    try:
        out = subprocess.run(["git", "rev-parse", "--short=12", "HEAD"], capture_output=True, text=True,
                             cwd=cwd or Path(__file__).resolve().parent, timeout=10)
        return out.stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def sha256(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def atomic_write_bytes(path: Path, data: bytes) -> None:
    tmp = Path(path).with_name(Path(path).name + ".tmp")
    tmp.write_bytes(data)
    os.replace(tmp, path)


def save_policy(folder: Path, tensors: dict, manifest: dict) -> Path:
    """Write weights + manifest (each atomically: write, then rename)."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    weights = folder / "weights.safetensors"
    tmp = folder / "weights.safetensors.tmp"
    save_file({k: v.detach().contiguous().cpu() for k, v in tensors.items()}, str(tmp))
    os.replace(tmp, weights)
    full = {"commit": git_commit(), "date": dt.datetime.now(dt.timezone.utc).isoformat(timespec="seconds"),
            **manifest, "sha256": sha256(weights)}
    missing = [k for k in REQUIRED if k not in full]
    if missing:
        raise PolicyFileError(f"manifest for {folder}: missing {missing}")
    atomic_write_bytes(folder / "manifest.json", (json.dumps(full, indent=2) + "\n").encode())
    return folder


def load_policy(folder: Path, expect: dict | None = None) -> tuple[dict, dict]:
    """(tensors, manifest) from ``folder``; PolicyFileError when anything is off.
    ``expect`` (e.g. {"kind": "gait", "obs_dim": 21}) must match the manifest."""
    folder = Path(folder)
    weights, mpath = folder / "weights.safetensors", folder / "manifest.json"
    for p in (weights, mpath):
        if not p.is_file():
            raise PolicyFileError(f"policy {folder.name!r}: {p} is missing (train it with scripts/train.py, "
                                  "or check the policies folder)")
    try:
        manifest = json.loads(mpath.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise PolicyFileError(f"policy {folder.name!r}: {mpath} is not valid JSON ({exc})") from None
    missing = [k for k in REQUIRED if k not in manifest]
    if missing:
        raise PolicyFileError(f"policy {folder.name!r}: manifest lacks {missing}")
    if sha256(weights) != manifest["sha256"]:
        raise PolicyFileError(f"policy {folder.name!r}: {weights.name} does not match the checksum in its "
                              "manifest (corrupt, truncated or replaced)")
    for key, value in (expect or {}).items():
        if manifest.get(key) != value:
            raise PolicyFileError(f"policy {folder.name!r}: manifest {key} = {manifest.get(key)!r}, expected {value!r}")
    try:
        tensors = load_file(str(weights))
    except (SafetensorError, OSError) as exc:
        raise PolicyFileError(f"policy {folder.name!r}: cannot read {weights.name} ({exc})") from None
    return tensors, manifest


def check_shapes(module: torch.nn.Module, tensors: dict, name: str) -> None:
    """Refuse weights that do not fit ``module`` (names and shapes), before loading them."""
    want = {k: tuple(v.shape) for k, v in module.state_dict().items()}
    got = {k: tuple(v.shape) for k, v in tensors.items()}
    if want != got:
        diff = sorted(set(want.items()) ^ set(got.items()))[:4]
        raise PolicyFileError(f"policy {name!r}: weights do not fit the network (first differences: {diff})")
