"""Patchwork terrains: phase 2's worlds, where the body meets more than one curriculum terrain.

A patchwork preset (worlds.yaml, ``adaptation_terrains`` with a ``patch`` key) cuts the
16 m x 16 m field into square patches ``patch`` metres across. Each patch is one curriculum
terrain, its *kind*: it takes that terrain's layers (the noise) and its friction. The rows of
patches across one axis of the field (drawn by the seed among +-x, +-y: the downhill axis) are
*stripes*. A stripe of a ``descent`` kind (T3, T5: a ``tilt_deg``) falls along the downhill
axis at its kind's slope, every patch of it that kind; the other stripes are level, each
patch drawn from the ``level`` kinds. Which stripes descend: each with probability
``descent_fraction``, or (``alternate``) every other one, so that every walk down the axis
crosses both. Heights are continuous: the stripes' slopes are summed
along the axis (the profile), and the kinds' noise is blended over ``blend`` metres at patch
borders. With ``goal: downhill`` the goal lies down the axis, so an episode crosses stripes.

Friction cannot vary inside one MuJoCo geom, so the model (cobra_sim.model) builds one
heightfield geom per patch, with its kind's friction; their border samples are shared.

A cave floor may take a patchwork too (worlds.yaml ``cave.patches``, ``make_cave_patches``): the
same stripes, the columns of patches falling along +x, laid over the cave's own floor, so that
the cave test meets more than one terrain.

``Patches.kind_at(x, y)`` names the curriculum terrain under a point: what a per-patch oracle
(a scripted switcher that knows the patch) reads, and what the Adaptors must infer by touch.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cobra_sim.params import ParamError


@dataclass
class Patches:
    size: float                    # m, a patch's side
    kinds: tuple[str, ...]         # the curriculum terrains the patches are made of
    grid: np.ndarray               # (rows, cols) int: index into kinds of each patch (rows along y)
    friction: tuple[float, ...]    # per kind
    origin: tuple[float, float]    # world (x, y) of the grid's corner

    def index_at(self, x: float, y: float) -> tuple[int, int]:
        """(row, col) of the patch holding world (x, y), clamped to the field."""
        rows, cols = self.grid.shape
        r = int(np.clip((y - self.origin[1]) // self.size, 0, rows - 1))
        c = int(np.clip((x - self.origin[0]) // self.size, 0, cols - 1))
        return r, c

    def kind_at(self, x: float, y: float) -> str:
        """The curriculum terrain (T1..T6) of the patch under world (x, y)."""
        return self.kinds[self.grid[self.index_at(x, y)]]


def _box_blur(a: np.ndarray, width: int) -> np.ndarray:
    """Separable moving average over ``width`` samples (edges padded with their value)."""
    if width <= 1:
        return a
    kernel = np.ones(width) / width
    for axis in (0, 1):
        pad = [(0, 0), (0, 0)]
        pad[axis] = (width // 2, width - 1 - width // 2)
        a = np.apply_along_axis(lambda v: np.convolve(v, kernel, mode="valid"), axis, np.pad(a, pad, mode="edge"))
    return a


def _blended_noise(patch_of: np.ndarray, kinds, curriculum: dict, cell: float, blend: int, rng, layers_fn) -> np.ndarray:
    """Each kind's noise (its worlds.yaml layers) where ``patch_of`` (per sample: the index into
    ``kinds`` of its patch) holds it, blended over ``blend`` samples at the patch borders."""
    noise = np.zeros(patch_of.shape)
    for i, k in enumerate(kinds):
        weight = _box_blur((patch_of == i).astype(float), blend)
        noise += weight * layers_fn(patch_of.shape, cell, curriculum[k]["layers"], rng)
    return noise


def _whole_cells(what: str, patch: float, cell: float) -> int:
    per = patch / cell
    if abs(per - round(per)) > 1e-6 or round(per) < 1:
        raise ParamError(f"{what}: patch {patch} m must be a whole number of cells ({cell} m)")
    return int(round(per))


def _check_kinds(what: str, spec: dict, curriculum: dict) -> tuple[list, list, tuple]:
    """(level, descent, kinds) of a patchwork ``spec``; ParamError unless they fit."""
    level, descent = list(spec["level"]), list(spec.get("descent", []))
    unknown = [k for k in level + descent if k not in curriculum]
    if unknown or not level:
        raise ParamError(f"{what}: patch kinds must be curriculum terrains {list(curriculum)}, "
                         f"with at least one level kind; got level {level}, descent {descent}")
    nested = [k for k in level + descent if "patch" in curriculum[k]]
    if nested:
        raise ParamError(f"{what}: patch kinds must be plain terrains, {nested} are patchworks themselves")
    flat = [k for k in descent if not curriculum[k]["tilt_deg"]]
    if flat:
        raise ParamError(f"{what}: descent kinds need a tilt_deg, {flat} have none")
    return level, descent, tuple(dict.fromkeys(level + descent))


def _striped(spec: dict, curriculum: dict, cell: float, shape: tuple[int, int], per: int, level: list,
             descent: list, kinds: tuple, rng, layers_fn):
    """(heights, grid, falls) of a field of ``shape`` samples (along the downhill axis, across it)
    cut into patches ``per`` samples across (the last ones cut short by the edge). The rows of
    patches across the axis are the stripes: ``falls[s]`` whether stripe s descends (all of it
    one descent kind, at its tilt or at ``spec``'s ``tilt_deg``), else each patch a level kind; ``grid`` [stripe, across] the
    index into ``kinds`` of each patch. Heights fall along the axis by the stripes' slopes (the
    profile, kinks rounded over ``blend``) and carry each kind's noise, blended at the borders."""
    n_along, n_across = shape
    count, across = max(1, -(-(n_along - 1) // per)), max(1, -(-(n_across - 1) // per))
    # the stripes: which rows (across the downhill axis) descend, and of which kind
    if not descent:
        falls = np.zeros(count, bool)
    elif spec.get("alternate", False):                 # every other stripe, from a seeded first one
        falls = (np.arange(count) + rng.integers(2)) % 2 == 0
    else:
        falls = rng.random(count) < float(spec.get("descent_fraction", 0.0))
    grid = np.empty((count, across), int)            # [stripe, along the stripe]
    slope = np.zeros(count)
    for s in range(count):
        if falls[s]:
            k = descent[rng.integers(len(descent))]
            grid[s] = kinds.index(k)
            slope[s] = math.tan(math.radians(spec.get("tilt_deg", curriculum[k]["tilt_deg"])))
        else:
            grid[s] = [kinds.index(level[i]) for i in rng.integers(len(level), size=across)]
    # the profile: down the axis (stripe index) the height falls by each stripe's slope
    sample_stripe = np.minimum(np.arange(n_along - 1) // per, count - 1)
    profile = np.concatenate([[0.0], -np.cumsum(slope[sample_stripe] * cell)])
    blend = max(1, int(round(float(spec.get("blend", 0.4)) / cell)))
    profile = _box_blur(profile[:, None], blend)[:, 0]            # round the kinks where slopes change
    patch_of = grid[np.ix_(np.minimum(np.arange(n_along) // per, count - 1),
                           np.minimum(np.arange(n_across) // per, across - 1))]
    noise = _blended_noise(patch_of, kinds, curriculum, cell, blend, rng, layers_fn)
    return noise + profile[:, None] - profile.mean(), grid, falls


def _descent_meta(spec: dict, curriculum: dict, descent: list, falls: np.ndarray, downhill: float) -> dict:
    steepest = spec.get("tilt_deg", max((curriculum[k]["tilt_deg"] for k in descent), default=0.0))
    return {"tilt_deg": float(steepest) if falls.any() else 0.0,
            "tilt_direction": (downhill + math.pi) % (2 * math.pi),      # uphill, as a tilted terrain's
            "goal": spec.get("goal", "any"), "stripes_descending": int(falls.sum())}


def make_cave_patches(spec: dict, curriculum: dict, cell: float, shape: tuple[int, int], rng, layers_fn):
    """(texture, Patches, meta) of a cave floor (worlds.yaml ``cave.patches``) of ``shape``
    samples (rows along y, from world (0, 0)): a patchwork as the phase-2 terrains' (the same
    keys but ``goal``), whose stripes are the columns of patches and whose downhill axis is +x,
    the way every cave's start corner faces its goal corner (evaluation.caves.corners). The
    texture (heights to add to the cave's floor) is the descents' profile and the kinds' noise;
    each patch takes its kind's friction. With ``tilt_deg`` every descent falls at that slope
    instead of its kind's (a cave's routes cross the descents at an angle, beside walls).
    ParamError for a spec that does not fit."""
    what = "cave patches"
    per = _whole_cells(what, float(spec["patch"]), cell)
    level, descent, kinds = _check_kinds(what, spec, curriculum)
    ny, nx = shape
    heights, grid, falls = _striped(spec, curriculum, cell, (nx, ny), per, level, descent, kinds, rng, layers_fn)
    patches = Patches(size=per * cell, kinds=kinds, grid=np.ascontiguousarray(grid.T),
                      friction=tuple(float(curriculum[k]["friction"]) for k in kinds), origin=(0.0, 0.0))
    return np.ascontiguousarray(heights.T), patches, _descent_meta(spec, curriculum, descent, falls, 0.0)


def make_patchwork(name: str, preset: dict, curriculum: dict, cell: float, size: float, rng, layers_fn):
    """(heights, Patches, meta) of patchwork ``preset`` on an n x n grid (n = size / cell + 1).
    ``curriculum``: worlds.yaml's terrains (the kinds); ``layers_fn(shape, cell, layers, rng)``:
    worlds._layers. ParamError for a preset that does not fit."""
    patch, n = float(preset["patch"]), int(round(size / cell)) + 1
    per = _whole_cells(f"terrain {name}", patch, cell)
    if abs(size / patch - round(size / patch)) > 1e-6:
        raise ParamError(f"terrain {name}: patch {patch} m must divide the field ({size} m)")
    level, descent, kinds = _check_kinds(f"terrain {name}", preset, curriculum)
    heights, grid, falls = _striped(preset, curriculum, cell, (n, n), per, level, descent, kinds, rng, layers_fn)
    # orient: the stripe axis runs along one of +x, -x, +y, -y (axis-aligned, so that every
    # patch is a rectangle of samples: a heightfield geom of its own)
    turn = int(rng.integers(4))
    heights, grid = np.rot90(heights, turn), np.rot90(grid, turn)
    # before turning, rows are y and the field falls toward +y; each np.rot90 turns the world
    # frame by -90 degrees ((x, y) -> (y, -x))
    downhill = (math.pi / 2 - turn * math.pi / 2) % (2 * math.pi)
    half = size / 2
    patches = Patches(size=patch, kinds=kinds, grid=np.ascontiguousarray(grid),
                      friction=tuple(float(curriculum[k]["friction"]) for k in kinds), origin=(-half, -half))
    return np.ascontiguousarray(heights), patches, _descent_meta(preset, curriculum, descent, falls, downhill)
