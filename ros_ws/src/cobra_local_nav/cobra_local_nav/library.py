"""The gait library (paper section 3.1): trained gait actors M1..M6 as frozen CPG-input
generators, and the shipped policies folder they load from. ROS-free: /local_nav, the
phase-2 env and scripts/evaluate.py all go through this module.

A gait actor maps the paper's 21-D robot state (cobra_sim.mdp; the Tac baseline's also
taxels) to CPG inputs
(R, omega, theta, delta), deterministically (the mean of its squashed Gaussian, eq. 11 with
u = mu). Its manifest says which action it was trained with (CobraCPG-v0's ``full`` 43 CPG
inputs, or the 6 ``wave`` parameters), so it is scaled back the same way. A ``residual``
gait's actor corrects a steered scripted gait (cobra_local_nav.residual); a ``steered_wave``
has no network: the steered gait with the fixed correction a CMA-ES search found
(learning.wave_search), which is what its one tensor holds.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import torch

from cobra_common.contract import N_JOINTS
from cobra_local_nav.cpg import action_bounds, split_action
from cobra_local_nav.gaits import FIELDS, wave_inputs
from cobra_local_nav.policy_files import PolicyFileError, check_shapes, load_policy
from cobra_local_nav.networks import SquashedGaussianActor, scale_action
from cobra_local_nav.residual import RESIDUAL_DIM, ResidualWave
from cobra_sim import mdp

LIBRARY = tuple(f"M{i}" for i in range(1, 7))       # the first library (phase 1 as the paper ran it)
# The new library (issues 17, 18): one gait per curriculum terrain T1..T6, each measured
# against that terrain's best scripted gait on held-out fields (docs/residual_gaits.md "The new
# library"); both shipped Adaptors, adaptive (decSAC) and sac, choose among it. M3 is
# sidewave_T3 since session 33 (results/library/README.md: 1.26x lateral rolling on held-out T3).
NEXT_LIBRARY = ("residual_T1", "residual_T2", "sidewave_T3", "residual_T4", "wave_T5", "residual_T6")
# The new library as it was until session 33, with wave_T3 as M3: the library of the results
# committed before then (results/*/ scripts name it, so that they still run what they ran).
LIBRARY_WAVE_T3 = ("residual_T1", "residual_T2", "wave_T3", "residual_T4", "wave_T5", "residual_T6")


POLICIES_ENV = "COBRA_POLICIES"


def policies_dir() -> Path:
    """The shipped policies folder: ros_ws/src/cobra_local_nav/policies, installed to
    share/cobra_local_nav/policies (README "Learning" lists what is in it), or the folder
    named by the environment variable COBRA_POLICIES (laid out the same way: how
    scripts/evaluate.py --policy runs a policy that is not shipped)."""
    override = os.environ.get(POLICIES_ENV)
    if override:
        if not Path(override).is_dir():
            raise PolicyFileError(f"{POLICIES_ENV}={override!r}: not a folder")
        return Path(override)
    from cobra_common.share import share_file
    return Path(share_file("cobra_local_nav", "policies"))


class GaitActor:
    """One trained gait actor (a policy folder of kind ``gait``) as state -> CPG inputs."""

    def __init__(self, folder: Path, n: int = N_JOINTS, kinds: tuple = ("gait",)):
        folder = Path(folder)
        tensors, manifest = load_policy(folder)
        if manifest["kind"] not in kinds:
            raise PolicyFileError(f"policy {folder.name!r}: kind {manifest['kind']!r}, expected one of {list(kinds)}")
        obs_dim = int(manifest["obs_dim"])
        if obs_dim < mdp.STATE_DIM:
            raise PolicyFileError(f"policy {folder.name!r}: obs_dim {obs_dim} < the {mdp.STATE_DIM}-D state")
        kwargs = manifest.get("env", {}).get("kwargs", {})
        kind = kwargs.get("action", "full")
        if kind not in ("full", "wave", "residual", "steered_wave"):
            raise PolicyFileError(f"policy {folder.name!r}: unknown action kind {kind!r} in its manifest")
        act_dim = {"full": 4 * n - 1, "wave": len(FIELDS), "residual": RESIDUAL_DIM, "steered_wave": RESIDUAL_DIM}[kind]
        self.residual, self.wave = None, None
        if kind in ("residual", "steered_wave"):    # a steered scripted gait, corrected
            try:
                if kind == "residual":
                    self.residual = ResidualWave(kwargs.get("base_gait", "sidewinding"), kwargs.get("residual_scale", 0.25),
                                                 kwargs.get("yaw_offset", 0.1), n, offset=kwargs.get("base_offset"))
                else:
                    self.residual, self.wave = steered_wave(kwargs, tensors, n)
            except ValueError as exc:
                raise PolicyFileError(f"policy {folder.name!r}: {exc}") from None
        if manifest["act_dim"] != act_dim:
            raise PolicyFileError(f"policy {folder.name!r}: act_dim {manifest['act_dim']} does not fit "
                                  f"the {kind!r} action ({act_dim})")
        self.actor = None
        self.obs_dim = obs_dim
        if self.wave is None:
            self.actor = SquashedGaussianActor(obs_dim, act_dim, tuple(manifest["hidden"]))
            check_shapes(self.actor, tensors, folder.name)
            self.actor.load_state_dict(tensors)
            self.actor.eval()
        self.name, self.manifest, self.kind, self.n = manifest["name"], manifest, kind, n
        if kind == "full":
            self.low, self.high = action_bounds(n)
        elif kind == "residual":
            self.low, self.high = -np.ones(act_dim), np.ones(act_dim)
        else:
            self.low = np.array([lo for lo, _ in FIELDS.values()])
            self.high = np.array([hi for _, hi in FIELDS.values()])

    def env_action(self, states: np.ndarray) -> np.ndarray:
        """(k, act_dim) actions in env units for (k, 21) states (a steered wave's: its fixed x)."""
        if self.wave is not None:
            return np.tile(self.wave, (len(states), 1))
        with torch.no_grad():
            a, _ = self.actor(torch.as_tensor(np.asarray(states, np.float32)), deterministic=True)
        return scale_action(a.numpy().astype(float), self.low, self.high)

    def inputs(self, obs: np.ndarray, pose: tuple | None = None, drove: bool = True):
        """(R, omega, theta, delta) for one observation (the 21-D state, or what it was trained
        on). A residual gait also needs ``pose`` = (x, y, yaw, goal_x, goal_y), once per policy
        step, for its base (its steering keeps evidence from step to step: ``reset()`` it at
        a new episode); ``drove``: whether the body followed this gait over the last step (in
        a library, GaitLibrary: the motion another gait made is no evidence for its steering)."""
        obs = np.asarray(obs, np.float32)
        if self.residual is not None:
            if pose is None:
                raise ValueError(f"{self.name}: a residual gait needs the pose and goal for its base")
            base = self.residual.base(*pose, evidence=drove)
            if self.wave is not None:                # no network: the search's wave itself
                return self.residual.inputs(base, self.wave)
            obs = np.concatenate([obs, self.residual.features()])
        if obs.shape != (self.obs_dim,):
            raise ValueError(f"{self.name}: expected an observation of {self.obs_dim} values, got {obs.shape}")
        a = self.env_action(obs[None])[0]
        if self.residual is not None:
            return self.residual.inputs(base, a)
        if self.kind == "wave":
            return wave_inputs(*a, n=self.n)
        return split_action(a, self.n)


    def reset(self) -> None:
        """A new episode (a residual gait's steering starts afresh)."""
        if self.residual is not None:
            self.residual.reset()


class GaitLibrary:
    """The library's gaits run side by side, as the Adaptors use them (CobraAdaptive-v0 in
    training, trained.AdaptivePolicy in /local_nav: one core for both). Each policy step every
    gait gives its CPG inputs; a steered gait (residual, steered wave) takes the last step's
    motion as evidence of its direction only if it drove the body, i.e. at least half the
    joints followed it (``selection``, the gait each joint followed over the last step)."""

    def __init__(self, gaits):
        self.gaits = list(gaits)
        self.m = len(self.gaits)
        self.reset()

    def reset(self) -> None:
        """A new episode: every gait's steering starts afresh, and none has driven yet."""
        for g in self.gaits:
            g.reset()
        self.selection = None

    def inputs(self, state: np.ndarray, pose: tuple):
        """The m gaits' CPG inputs for one 21-D state: R, omega, delta (m, n), theta (m, n-1)."""
        n = N_JOINTS if self.selection is None else len(self.selection)
        drove = (np.ones(self.m, bool) if self.selection is None
                 else np.bincount(self.selection, minlength=self.m) * 2 >= n)
        parts = [g.inputs(state, pose, bool(d)) for g, d in zip(self.gaits, drove)]
        return tuple(np.stack([p[k] for p in parts]) for k in range(4))

    def followed(self, selection) -> None:
        """The gait each joint follows until the next step (one-hot; a mixture's largest weight)."""
        self.selection = np.asarray(selection, np.int64).reshape(-1)


def linked_policies(root: Path, chosen: dict) -> Path:
    """Fill the folder ``root`` with a link to every shipped policy and to each of ``chosen``
    ({name: policy folder}, in place of a shipped one of the same name): a policies folder for
    COBRA_POLICIES that runs policies not shipped beside the shipped ones. Returns ``root``."""
    root, chosen = Path(root), {name: Path(folder).resolve() for name, folder in chosen.items()}
    for entry in policies_dir().iterdir():
        if entry.is_dir() and entry.name not in chosen:
            (root / entry.name).symlink_to(entry.resolve(), target_is_directory=True)
    for name, folder in chosen.items():
        (root / name).symlink_to(folder, target_is_directory=True)
    return root


def steered_wave(kwargs: dict, tensors: dict, n: int = N_JOINTS) -> tuple[ResidualWave, np.ndarray]:
    """A policy of action kind ``steered_wave`` (learning.wave_search.export_wave): the steered
    ``base_gait`` with the fixed wave correction ``x`` that a CMA-ES search found, stored as the
    policy's one tensor (its 7 numbers are what the search learnt, so they are what the
    checksum covers). No network: (ResidualWave at scale 1, x), run as ``inputs(base, x)``,
    exactly as the search ran it. ValueError says what does not fit."""
    if set(tensors) != {"x"}:
        raise ValueError(f"a steered wave holds one tensor 'x', got {sorted(tensors)}")
    x = tensors["x"].detach().cpu().numpy().astype(float)
    if x.shape != (RESIDUAL_DIM,) or not np.all(np.abs(x) <= 1.0):
        raise ValueError(f"a steered wave's x must be {RESIDUAL_DIM} numbers in [-1, 1], got shape {x.shape}")
    wave = ResidualWave(kwargs.get("base_gait", "sidewinding"), 1.0, kwargs.get("yaw_offset", 0.1), n)
    return wave, x


def load_library(names=LIBRARY, folder: Path | None = None, n: int = N_JOINTS) -> list[GaitActor]:
    """The gait actors ``names`` from the policies folder; PolicyFileError names what is missing."""
    root = Path(folder) if folder is not None else policies_dir()
    return [GaitActor(root / name, n) for name in names]


def library_sha256(library: list[GaitActor]) -> dict:
    """{name: sha256 of its weights} of these gaits: what an Adaptor policy was trained over."""
    return {g.name: g.manifest["sha256"] for g in library}


def adaptor_library(manifest: dict, n: int = N_JOINTS) -> list[GaitActor]:
    """The library gaits an Adaptor policy's ``manifest`` chooses among, checked to be the
    ones it was trained over (check_library)."""
    library = load_library(tuple(manifest.get("library_sha256") or LIBRARY), n=n)
    check_library(manifest, library)
    return library


def check_library(manifest: dict, library: list[GaitActor]) -> None:
    """PolicyFileError unless the Adaptors of ``manifest`` were trained over exactly these
    gaits (their one-hot choices index the library: another M_i is another policy)."""
    name, want = manifest.get("name"), manifest.get("library_sha256")
    if not isinstance(want, dict):
        raise PolicyFileError(f"policy {name!r}: its manifest does not say which gait library it was trained "
                              "over (library_sha256): retrain it with scripts/train.py adaptors")
    have = library_sha256(library)
    if want != have:
        changed = sorted(k for k in set(want) | set(have) if want.get(k) != have.get(k))
        raise PolicyFileError(f"policy {name!r}: trained over another gait library ({', '.join(changed)} differ "
                              "from the shipped ones): retrain it with scripts/train.py adaptors")
