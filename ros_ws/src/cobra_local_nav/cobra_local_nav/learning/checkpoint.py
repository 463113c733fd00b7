"""Checkpoints of a training run: the full one a killed run resumes from, and a compact one
small enough to commit, so that a run outlives the machine it started on.

- Full (``save_checkpoint``, every ``checkpoint_every`` env steps): ``checkpoints/step_<n>/``
  with the learner's state (networks, optimizers, temperature, update counter) via torch.save,
  loaded back with weights_only=True; the whole replay as .npz without pickle; counters and
  the replay's RNG state as JSON. Written to a .tmp folder and renamed, then ``latest``
  pointed at it (write + rename); the last ``keep`` are kept.
- Compact (``save_compact``, at the same times): ``compact/`` with the same learner state and
  counters, a uniform sample of at most ``max_mb`` MB of the replay (not the whole buffer:
  200k transitions are 40 MB), and the run's progress.csv and best actor, so that
  ``train(resume_from=...)`` in a new run folder carries on the counters and the curve. What
  is lost is the rest of the replay, which the run collects again.
"""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import numpy as np
import torch

from cobra_local_nav.learning.replay import ReplayBuffer

COMPACT_FILES = ("progress.csv", "best_actor.safetensors")     # carried with a compact checkpoint


def _write_state(folder: Path, sac, data: dict, counters: dict, replay_meta: dict) -> None:
    torch.save(sac.state_dict(), folder / "sac.pt")
    np.savez(folder / "replay.npz", **data)
    (folder / "state.json").write_text(json.dumps({"counters": counters, "replay": replay_meta}))


def _read_state(folder: Path, sac):
    state = torch.load(folder / "sac.pt", weights_only=True)
    sac.load_state_dict(state)
    meta = json.loads((folder / "state.json").read_text())
    with np.load(folder / "replay.npz", allow_pickle=False) as z:
        data = {k: z[k] for k in z.files}
    return data, meta


def _swap_in(tmp: Path, final: Path) -> None:
    """``tmp`` becomes ``final``: the old one is renamed aside first and removed after, so a
    kill leaves a whole folder under one of the two names (the gap is two renames)."""
    old = final.with_name(final.name + ".old")
    shutil.rmtree(old, ignore_errors=True)
    if final.exists():
        os.replace(final, old)
    os.replace(tmp, final)
    shutil.rmtree(old, ignore_errors=True)


def save_checkpoint(run: Path, sac, buf: ReplayBuffer, counters: dict, keep: int = 2) -> Path:
    root = Path(run) / "checkpoints"
    root.mkdir(parents=True, exist_ok=True)
    final = root / f"step_{counters['env_steps']:09d}"
    tmp = root / (final.name + ".tmp")
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir()
    state = buf.state()
    _write_state(tmp, sac, state["data"], counters, {k: v for k, v in state.items() if k != "data"})
    _swap_in(tmp, final)
    latest_tmp = root / "latest.tmp"
    latest_tmp.write_text(final.name)
    os.replace(latest_tmp, root / "latest")
    for old in sorted(p for p in root.glob("step_*") if p.is_dir() and not p.name.endswith(".tmp"))[:-keep]:
        shutil.rmtree(old)
    return final


def load_checkpoint(run: Path, sac):
    root = Path(run) / "checkpoints"
    latest = root / "latest"
    if not latest.is_file():
        raise FileNotFoundError(f"no checkpoint to resume in {root} (start without --resume)")
    data, meta = _read_state(root / latest.read_text().strip(), sac)
    return ReplayBuffer.from_state({"data": data, **meta["replay"]}), meta["counters"]


def save_compact(run: Path, sac, buf: ReplayBuffer, counters: dict, max_mb: float = 4.0) -> Path:
    """``run/compact/``: the learner, the counters, a uniform sample of at most ``max_mb`` MB
    of the replay (drawn with a generator of its own: the replay's RNG is not advanced) and
    the run's COMPACT_FILES."""
    run = Path(run)
    state = buf.state()
    per = sum(v[:1].nbytes for v in state["data"].values())           # bytes per transition
    keep = int(min(buf.size, max(0.0, max_mb) * 2**20 // max(per, 1)))
    rng = np.random.default_rng(counters["env_steps"])
    idx = np.sort(rng.choice(buf.size, size=keep, replace=False)) if keep < buf.size else np.arange(buf.size)
    final, tmp = run / "compact", run / "compact.tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir(parents=True)
    meta = {k: v for k, v in state.items() if k != "data"}
    meta.update(sample=int(keep), of=int(buf.size))
    _write_state(tmp, sac, {k: v[idx] for k, v in state["data"].items()}, counters, meta)
    for name in COMPACT_FILES:
        if (run / name).is_file():
            shutil.copy(run / name, tmp / name)
    _swap_in(tmp, final)
    return final


def load_compact(folder: Path, sac, run: Path, capacity: int):
    """Restore the learner from a compact checkpoint ``folder`` into ``run`` (its progress.csv
    and best actor copied there, unless the run has its own); returns (replay, counters): a
    buffer of ``capacity`` holding the sample, and the counters the run carries on from."""
    folder = Path(folder)
    if not (folder / "state.json").is_file() or not (folder / "sac.pt").is_file():
        raise FileNotFoundError(f"{folder}: not a compact checkpoint (expected sac.pt, replay.npz and "
                                "state.json, as a run's compact/ holds them)")
    data, meta = _read_state(folder, sac)
    n = len(data["rew"])
    buf = ReplayBuffer(data["obs"].shape[1], data["act"].shape[1], capacity)
    buf.add_batch(data)
    if isinstance(meta["replay"].get("rng"), dict):
        buf.rng.bit_generator.state = meta["replay"]["rng"]
    buf.added = max(n, int(meta["replay"].get("added", n)))            # the warm-up is gone from it
    for name in COMPACT_FILES:
        if (folder / name).is_file() and not (Path(run) / name).exists():
            shutil.copy(folder / name, Path(run) / name)
    return buf, meta["counters"]
