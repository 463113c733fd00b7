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


def make_patchwork(name: str, preset: dict, curriculum: dict, cell: float, size: float, rng, layers_fn):
    """(heights, Patches, meta) of patchwork ``preset`` on an n x n grid (n = size / cell + 1).
    ``curriculum``: worlds.yaml's terrains (the kinds); ``layers_fn(shape, cell, layers, rng)``:
    worlds._layers. ParamError for a preset that does not fit."""
    patch, n = float(preset["patch"]), int(round(size / cell)) + 1
    per = patch / cell
    if abs(per - round(per)) > 1e-6 or abs(size / patch - round(size / patch)) > 1e-6:
        raise ParamError(f"terrain {name}: patch {patch} m must be a whole number of cells ({cell} m) and "
                         f"divide the field ({size} m)")
    per, count = int(round(per)), int(round(size / patch))
    level, descent = list(preset["level"]), list(preset.get("descent", []))
    unknown = [k for k in level + descent if k not in curriculum]
    if unknown or not level:
        raise ParamError(f"terrain {name}: patch kinds must be curriculum terrains {list(curriculum)}, "
                         f"with at least one level kind; got level {level}, descent {descent}")
    flat = [k for k in descent if not curriculum[k]["tilt_deg"]]
    if flat:
        raise ParamError(f"terrain {name}: descent kinds need a tilt_deg, {flat} have none")
    kinds = tuple(dict.fromkeys(level + descent))
    # the stripes: which rows (across the downhill axis) descend, and of which kind
    if not descent:
        falls = np.zeros(count, bool)
    elif preset.get("alternate", False):                 # every other stripe, from a seeded first one
        falls = (np.arange(count) + rng.integers(2)) % 2 == 0
    else:
        falls = rng.random(count) < float(preset.get("descent_fraction", 0.0))
    grid = np.empty((count, count), int)            # [stripe, along the stripe]
    slope = np.zeros(count)
    for s in range(count):
        if falls[s]:
            k = descent[rng.integers(len(descent))]
            grid[s] = kinds.index(k)
            slope[s] = math.tan(math.radians(curriculum[k]["tilt_deg"]))
        else:
            grid[s] = [kinds.index(level[i]) for i in rng.integers(len(level), size=count)]
    # the profile: down the axis (stripe index) the height falls by each stripe's slope
    sample_stripe = np.minimum(np.arange(n - 1) // per, count - 1)
    profile = np.concatenate([[0.0], -np.cumsum(slope[sample_stripe] * cell)])
    blend = max(1, int(round(float(preset.get("blend", 0.4)) / cell)))
    profile = _box_blur(profile[:, None], blend)[:, 0]            # round the kinks where slopes change
    # each kind's noise, blended across patch borders
    sample_patch = np.minimum(np.arange(n) // per, count - 1)
    patch_of = grid[np.ix_(sample_patch, sample_patch)]          # (along the axis, across it)
    noise = np.zeros((n, n))
    for i, k in enumerate(kinds):
        weight = _box_blur((patch_of == i).astype(float), blend)
        noise += weight * layers_fn((n, n), cell, curriculum[k]["layers"], rng)
    heights = noise + profile[:, None] - profile.mean()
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
    meta = {"tilt_deg": float(max((curriculum[k]["tilt_deg"] for k in descent), default=0.0)) if falls.any() else 0.0,
            "tilt_direction": (downhill + math.pi) % (2 * math.pi),      # uphill, as a tilted terrain's
            "goal": preset.get("goal", "any"), "stripes_descending": int(falls.sum())}
    return np.ascontiguousarray(heights), patches, meta
