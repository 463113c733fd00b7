"""Shipped gaits as teachers of a phase-1 run (training's, not the runtime's): which shipped
policies are one whole-body gait (M1..M6 and the residual gaits; TrainConfig.warmup may name
one), and the actor of one, checked to fit the env it is to teach."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
from gymnasium import spaces

from cobra_local_nav import library
from cobra_local_nav.library import GaitActor
from cobra_local_nav.networks import SquashedGaussianActor
from cobra_local_nav.policy_files import PolicyFileError


TEACHER_KWARGS = ("action", "base_gait", "residual_scale", "yaw_offset", "base_offset")


def gait_teachers(folder: Path | None = None) -> tuple[str, ...]:
    """The shipped policies that are one whole-body gait (manifest kind ``gait``: M1..M6 and
    the residual gaits): what a phase-1 run may start from (TrainConfig.warmup)."""
    root = Path(folder) if folder is not None else library.policies_dir()
    names = []
    for manifest in sorted(root.glob("*/manifest.json")):
        try:
            if json.loads(manifest.read_text()).get("kind") == "gait":
                names.append(manifest.parent.name)
        except (OSError, ValueError):
            continue                     # a broken folder is no teacher (load_policy says why if named)
    return tuple(names)


def load_teacher(name: str, env, folder: Path | None = None) -> SquashedGaussianActor:
    """The actor of the shipped gait ``name`` (a library gait, or a residual gait) as a
    warm-up teacher (and starting actor) for another phase-1 run in ``env`` (CobraCPG-v0):
    PolicyFileError unless it was trained on the same observation and action (for a residual
    gait: the same base gait, scale and offsets, which give its actions their meaning)."""
    root = Path(folder) if folder is not None else library.policies_dir()
    if name not in gait_teachers(root):
        raise PolicyFileError(f"teacher {name!r}: not a shipped gait ({', '.join(gait_teachers(root))})")
    gait = GaitActor(root / name)
    if gait.actor is None:
        raise PolicyFileError(f"teacher {name!r}: a steered wave has no actor to start from; train a residual over "
                              "it instead (env kwargs base_gait and base_offset: its search's result.json)")
    want_obs, want_act = int(spaces.flatdim(env.observation_space)), int(np.prod(env.action_space.shape))
    kind = env.get_wrapper_attr("action_kind")
    if (gait.obs_dim, gait.manifest["act_dim"], gait.kind) != (want_obs, want_act, kind):
        raise PolicyFileError(f"teacher {name!r}: trained on {gait.obs_dim}-D observations and the {gait.kind!r} "
                              f"action, this env has {want_obs}-D and {kind!r}")
    if kind == "residual":
        have = gait.manifest["env"]["kwargs"]
        want = env.spec.kwargs           # what gym.make was given (rollout.make_env)
        differ = [f"{k} {have.get(k)!r} vs {want.get(k)!r}" for k in TEACHER_KWARGS if have.get(k) != want.get(k)]
        if differ:
            raise PolicyFileError(f"teacher {name!r}: a residual of another base ({', '.join(differ)})")
    return gait.actor
