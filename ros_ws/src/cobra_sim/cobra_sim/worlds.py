"""The robot's worlds: curriculum terrains T1-T8 and 155 m x 102 m caves, as heightfields.

Both come from config/worlds.yaml and a seed. A :class:`World` holds the heights on a
regular grid (rows along y, columns along x) and, for caves, the occupancy of the 4 m blocks
the planner works on. ``World.origin`` is the world position of height sample (0, 0); the
world frame is the odom frame (REP-105): x east, y north, z up.

Caves (paper section 4): a cellular automaton on the block grid makes the layout, a flood
fill keeps its largest 4-connected free region, the floor is fBm noise (with ``cave.patches``,
patches of curriculum terrains laid over it: cobra_sim.patchwork) and the wall blocks are
raised ``wall_height`` above it.
"""

from __future__ import annotations

import copy
import math
import os
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import numpy as np
import yaml

from cobra_sim.noise import fbm
from cobra_sim.patchwork import Patches, make_cave_patches, make_patchwork
from cobra_sim.params import ParamError
from cobra_sim.resources import config_path

FREE, WALL = 0, 100  # OccupancyGrid values of the block grid


@dataclass
class World:
    name: str
    description: str
    heights: np.ndarray            # (ny, nx) float64, metres
    cell: float                    # m between samples
    origin: tuple[float, float]    # world (x, y) of sample [0, 0]
    friction: float
    seed: int
    blocks: np.ndarray | None = None   # (by, bx) int8 of FREE/WALL, caves only
    block: float = 4.0
    meta: dict = field(default_factory=dict)
    patches: Patches | None = None      # a patchwork's patches (cobra_sim.patchwork): kind and friction each

    @property
    def size(self) -> tuple[float, float]:
        ny, nx = self.heights.shape
        return ((nx - 1) * self.cell, (ny - 1) * self.cell)

    @property
    def center(self) -> tuple[float, float]:
        sx, sy = self.size
        return (self.origin[0] + sx / 2, self.origin[1] + sy / 2)

    def default_start(self) -> tuple[float, float]:
        """The centre for a terrain; for a cave, the free block centre nearest to its centre."""
        if self.blocks is None:
            return self.center
        rows, cols = np.nonzero(self.blocks == FREE)
        centres = np.array([self.block_center(r, c) for r, c in zip(rows, cols)])
        best = np.argmin(np.hypot(centres[:, 0] - self.center[0], centres[:, 1] - self.center[1]))
        return (float(centres[best, 0]), float(centres[best, 1]))

    def contains(self, x: float, y: float, margin: float = 0.0) -> bool:
        ny, nx = self.heights.shape
        x0, y0 = self.origin
        return (x0 + margin <= x <= x0 + (nx - 1) * self.cell - margin
                and y0 + margin <= y <= y0 + (ny - 1) * self.cell - margin)

    def height_at(self, x, y):
        """Bilinear height at world (x, y); points outside are clamped to the edge."""
        ny, nx = self.heights.shape
        gx = np.clip((np.asarray(x, float) - self.origin[0]) / self.cell, 0, nx - 1 - 1e-9)
        gy = np.clip((np.asarray(y, float) - self.origin[1]) / self.cell, 0, ny - 1 - 1e-9)
        ix, iy = gx.astype(int), gy.astype(int)
        fx, fy = gx - ix, gy - iy
        h = self.heights
        return ((1 - fx) * (1 - fy) * h[iy, ix] + fx * (1 - fy) * h[iy, ix + 1]
                + (1 - fx) * fy * h[iy + 1, ix] + fx * fy * h[iy + 1, ix + 1])

    def traversability_grid(self) -> dict:
        """The /map of this world: cobra_sim.traversability on config/worlds.yaml's limits."""
        from cobra_sim.traversability import traversability_grid
        return traversability_grid(self, world_config()["traversability"])

    def block_of(self, x: float, y: float) -> tuple[int, int]:
        """(row, col) of the block holding world point (x, y)."""
        return (int((y - self.origin[1]) // self.block), int((x - self.origin[0]) // self.block))

    def block_center(self, row: int, col: int) -> tuple[float, float]:
        sx, sy = self.size
        x0, y0 = col * self.block, row * self.block
        x1, y1 = min(x0 + self.block, sx), min(y0 + self.block, sy)
        return (self.origin[0] + (x0 + x1) / 2, self.origin[1] + (y0 + y1) / 2)


WORLDS_ENV = "COBRA_WORLDS"     # a draft worlds.yaml to use instead (terrain design: README "Worlds")


@lru_cache(maxsize=1)
def _config_text() -> str:
    draft = os.environ.get(WORLDS_ENV)
    if draft:
        if not Path(draft).is_file():
            raise ParamError(f"{WORLDS_ENV}={draft!r}: not a file (a worlds.yaml to use instead of the package's)")
        return Path(draft).read_text()
    return config_path("worlds.yaml").read_text()


def _worlds_schema() -> dict:
    from cobra_common.yaml_config import integer, mapping_of, number, record
    layer = record({"amplitude": number(0.0, 10.0), "wavelength": number(0.0, 1000.0, exclusive_lo=True),
                    "octaves": integer(1, 10), "ridged": {"type": "boolean"}},
                   {"threshold": {**number(0.0), "exclusiveMaximum": 1.0}, "step": number(0.0, 10.0, exclusive_lo=True)})
    terrain = record({"description": {"type": "string"}, "friction": number(0.0, 5.0, exclusive_lo=True),
                      "tilt_deg": number(-45.0, 45.0), "layers": {"type": "array", "items": layer}},
                     {"goal": {"enum": ["any", "downhill"]}})
    fraction = number(0.0, 1.0)
    kinds = {"type": "array", "items": {"type": "string"}}
    patchwork = record({"description": {"type": "string"}, "patch": number(0.0, 100.0, exclusive_lo=True),
                        "level": {**kinds, "minItems": 1}},
                       {"descent": kinds, "descent_fraction": fraction, "alternate": {"type": "boolean"},
                        "blend": number(0.0, 10.0),
                        "goal": {"enum": ["any", "downhill"]}})
    phase2 = {"if": {"required": ["patch"]}, "then": patchwork, "else": terrain}
    return record({
        "cell": number(0.0, 10.0, exclusive_lo=True), "terrain_size": number(0.0, 1000.0, exclusive_lo=True),
        "terrains": mapping_of(phase2),
        "cave": record({"width": number(0.0, exclusive_lo=True), "height": number(0.0, exclusive_lo=True),
                        "block": number(0.0, exclusive_lo=True), "wall_fill": fraction, "ca_iterations": integer(0, 100),
                        "min_free_fraction": fraction, "wall_height": number(0.0, exclusive_lo=True),
                        "friction": number(0.0, 5.0, exclusive_lo=True), "floor": {"type": "array", "items": layer}},
                       {"patches": record({"patch": number(0.0, 1000.0, exclusive_lo=True), "level": {**kinds, "minItems": 1}},
                                          {"descent": kinds, "descent_fraction": fraction, "alternate": {"type": "boolean"},
                                           "blend": number(0.0, 10.0), "tilt_deg": number(0.0, 45.0)})}),
        "traversability": record({"resolution": number(0.0, exclusive_lo=True), "lethal_slope_deg": number(0.0, 90.0),
                                  "lethal_roughness": number(0.0, exclusive_lo=True)})},
        {"adaptation_terrains": mapping_of(phase2),
         "seeds": record({k: {"type": "array", "items": integer(0, 2**31 - 1), "minItems": 2, "maxItems": 2}
                          for k in SEED_RANGES})})


@lru_cache(maxsize=1)
def _checked_config() -> str:
    from cobra_common.yaml_config import ConfigError, check
    try:
        data = yaml.safe_load(_config_text())
    except yaml.YAMLError as exc:
        raise ConfigError(f"worlds.yaml: not valid YAML ({exc})") from None
    check(data, _worlds_schema(), "worlds.yaml")
    return _config_text()


SEED_RANGES = ("terrain_train", "terrain_eval", "cave_train", "cave_eval")


def seed_range(which: str) -> tuple[int, int]:
    """worlds.yaml ``seeds.<which>``: an inclusive (first, last) range; the ranges of one kind
    (terrain, cave) must not overlap, so that nothing is trained on what it is judged on."""
    if which not in SEED_RANGES:
        raise ParamError(f"seed range: unknown {which!r}; choose one of {list(SEED_RANGES)}")
    seeds = world_config().get("seeds", {})
    if set(seeds) != set(SEED_RANGES):
        raise ParamError(f"worlds.yaml seeds: expected the ranges {list(SEED_RANGES)}, got {sorted(seeds)}")
    for kind in ("terrain", "cave"):
        (a0, a1), (b0, b1) = seeds[f"{kind}_train"], seeds[f"{kind}_eval"]
        if a1 < a0 or b1 < b0 or not (a1 < b0 or b1 < a0):
            raise ParamError(f"worlds.yaml seeds: {kind}_train {seeds[f'{kind}_train']} and {kind}_eval "
                             f"{seeds[f'{kind}_eval']} must be ranges [first, last] that do not overlap")
    lo, hi = seeds[which]
    return int(lo), int(hi)


def seed_list(which: str) -> list[int]:
    """Every seed of ``seed_range(which)``, in order."""
    lo, hi = seed_range(which)
    return list(range(lo, hi + 1))


@lru_cache(maxsize=2)
def _parsed(text: str) -> dict:
    return yaml.safe_load(text)


def world_config() -> dict:
    """worlds.yaml, checked against its schema (unknown keys, types and ranges: ConfigError): a
    fresh copy each call, parsed once (a training run draws a new heightfield every episode, and
    parsing the file each time was half of make_terrain's time)."""
    return copy.deepcopy(_parsed(_checked_config()))


def terrain_names() -> list[str]:
    return list(world_config()["terrains"])


def adaptation_terrain_names() -> list[str]:
    """The phase-2 training terrains P1.. (worlds.yaml ``adaptation_terrains``)."""
    return list(world_config().get("adaptation_terrains", {}))


def _presets(cfg: dict) -> dict:
    """Every terrain preset of worlds.yaml by name: the curriculum's T1..T8, then phase 2's P1..
    (their order mixes into each heightfield's seed: make_terrain)."""
    return {**cfg["terrains"], **cfg.get("adaptation_terrains", {})}


def patchwork_names() -> list[str]:
    """The terrains made of patches (cobra_sim.patchwork), where a per-patch oracle exists: the
    phase-2 P1.. and the held-out T7 and T8."""
    return [n for n, p in _presets(world_config()).items() if "patch" in p]


def check_seed(seed, name: str = "seed") -> int:
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
        raise ParamError(f"{name}: expected a non-negative integer, got {type(seed).__name__} {seed!r}")
    if seed < 0:
        raise ParamError(f"{name}: expected a non-negative integer, got {seed}")
    return int(seed)


def _layers(shape, cell, layers, rng) -> np.ndarray:
    """The sum of the layers (worlds.yaml: terrains' ``layers``).

    A layer with a ``threshold`` t keeps only the noise above t (of its [0, 1] range) and
    lays it on flat ground, 0 to ``amplitude``: isolated mounds (boulders). A layer with a
    ``step`` (m) is rounded to multiples of it: flat terraces and risers ``step`` high, one
    cell wide (stones with steep sides, stairs)."""
    heights = np.zeros(shape)
    for layer in layers:
        pattern = fbm(shape, cell, layer["wavelength"], rng, octaves=layer["octaves"],
                      ridged=layer["ridged"])
        if "threshold" in layer:  # mounds on flat ground
            unit = pattern if layer["ridged"] else (pattern + 1.0) / 2.0
            pattern = np.maximum(unit - layer["threshold"], 0.0) / (1.0 - layer["threshold"])
        elif layer["ridged"]:     # crests up, ditches between them, zero mean
            pattern = 2.0 * pattern - 1.0
        height = layer["amplitude"] * pattern
        if "step" in layer:
            height = np.round(height / layer["step"]) * layer["step"]
        heights += height
    return heights


def make_terrain(name: str, seed: int = 0) -> World:
    """Terrain ``name``: a curriculum one (T1..T8) or a phase-2 one (P1..), centred on the
    world origin. A preset with a ``patch`` key (P1.., and the held-out T7 and T8) is a patchwork
    of the plain curriculum terrains."""
    cfg = world_config()
    presets = _presets(cfg)
    if name not in presets:
        raise ParamError(f"terrain: unknown preset {name!r}; choose one of {list(presets)}")
    seed = check_seed(seed, "terrain_seed")
    preset, cell, size = presets[name], cfg["cell"], cfg["terrain_size"]
    n = int(round(size / cell)) + 1
    # The preset's index is mixed into the seed, so T1 and T2 with one seed still differ.
    rng = np.random.default_rng([seed, list(presets).index(name)])
    if "patch" in preset:                 # a patchwork of curriculum terrains (phase 2)
        heights, patches, meta = make_patchwork(name, preset, cfg["terrains"], cell, size, rng, _layers)
        return World(name=name, description=preset["description"], heights=heights, cell=cell,
                     origin=(-size / 2, -size / 2), friction=max(patches.friction), seed=seed, meta=meta,
                     patches=patches)
    heights = _layers((n, n), cell, preset["layers"], rng)
    direction = 0.0
    if preset["tilt_deg"]:
        direction = rng.uniform(0.0, 2.0 * math.pi)
        coords = (np.arange(n) - (n - 1) / 2) * cell
        ys, xs = np.meshgrid(coords, coords, indexing="ij")
        heights += math.tan(math.radians(preset["tilt_deg"])) * (
            xs * math.cos(direction) + ys * math.sin(direction))
    return World(name=name, description=preset["description"], heights=heights, cell=cell,
                 origin=(-size / 2, -size / 2), friction=float(preset["friction"]), seed=seed,
                 meta={"tilt_deg": preset["tilt_deg"], "tilt_direction": direction,
                       "goal": preset.get("goal", "any")})


def _largest_region(free: np.ndarray) -> np.ndarray:
    """Mask of the largest 4-connected region of ``free`` (iterative flood fill)."""
    labels = np.zeros(free.shape, int)
    best, best_size, current = 0, 0, 0
    for start in zip(*np.nonzero(free)):
        if labels[start]:
            continue
        current += 1
        stack, size = [start], 0
        labels[start] = current
        while stack:
            r, c = stack.pop()
            size += 1
            for nr, nc in ((r + 1, c), (r - 1, c), (r, c + 1), (r, c - 1)):
                if 0 <= nr < free.shape[0] and 0 <= nc < free.shape[1] and free[nr, nc] \
                        and not labels[nr, nc]:
                    labels[nr, nc] = current
                    stack.append((nr, nc))
        if size > best_size:
            best, best_size = current, size
    return labels == best if best else np.zeros_like(free)


def cave_layout(seed: int, cfg: dict | None = None) -> np.ndarray:
    """The block grid of cave ``seed``: (rows, cols) of FREE/WALL, one connected free region."""
    cfg = cfg or world_config()["cave"]
    rows = math.ceil(cfg["height"] / cfg["block"])
    cols = math.ceil(cfg["width"] / cfg["block"])
    for attempt in range(100):
        rng = np.random.default_rng([check_seed(seed, "cave_seed"), attempt])
        wall = rng.random((rows, cols)) < cfg["wall_fill"]
        for _ in range(cfg["ca_iterations"]):
            padded = np.pad(wall, 1, constant_values=True)
            neighbours = sum(padded[1 + dr:1 + dr + rows, 1 + dc:1 + dc + cols]
                             for dr in (-1, 0, 1) for dc in (-1, 0, 1))
            wall = neighbours >= 5
        wall[0, :] = wall[-1, :] = wall[:, 0] = wall[:, -1] = True
        free = _largest_region(~wall)
        if free.mean() >= cfg["min_free_fraction"]:
            return np.where(free, FREE, WALL).astype(np.int8)
    raise RuntimeError(f"cave {seed}: no layout with {cfg['min_free_fraction']:.0%} free area")


def make_cave(seed: int = 0) -> World:
    """A 155 m x 102 m cave: uneven floor, walls on the WALL blocks, origin at (0, 0)."""
    seed = check_seed(seed, "cave_seed")
    full = world_config()
    cfg, cell = full["cave"], full["cell"]
    blocks = cave_layout(seed, cfg)
    nx = int(round(cfg["width"] / cell)) + 1
    ny = int(round(cfg["height"] / cell)) + 1
    rng = np.random.default_rng([seed, 1000])
    heights = _layers((ny, nx), cell, cfg["floor"], rng)
    # Sample (i, j) at world (j*cell, i*cell) lies in block (i*cell // block, j*cell // block).
    brow = np.minimum((np.arange(ny) * cell // cfg["block"]).astype(int), blocks.shape[0] - 1)
    bcol = np.minimum((np.arange(nx) * cell // cfg["block"]).astype(int), blocks.shape[1] - 1)
    patches, friction, meta = None, float(cfg["friction"]), {"wall_height": cfg["wall_height"]}
    if "patches" in cfg:        # curriculum terrains laid over the floor (cobra_sim.patchwork), own draws
        texture, patches, stripes = make_cave_patches(cfg["patches"], full["terrains"], cell, (ny, nx),
                                                      np.random.default_rng([seed, 2000]), _layers)
        heights += texture
        friction = max(patches.friction)
        meta.update(tilt_deg=stripes["tilt_deg"], stripes_descending=stripes["stripes_descending"])
    heights += cfg["wall_height"] * (blocks[np.ix_(brow, bcol)] == WALL)
    return World(name=f"cave_{seed}", description=f"cave layout {seed}", heights=heights,
                 cell=cell, origin=(0.0, 0.0), friction=friction, seed=seed,
                 blocks=blocks, block=cfg["block"], meta=meta, patches=patches)


def make_world(kind: str, name: str = "T1", seed: int = 0) -> World:
    """``kind`` 'terrain' (preset ``name``) or 'cave'."""
    if kind == "terrain":
        return make_terrain(name, seed)
    if kind == "cave":
        return make_cave(seed)
    raise ParamError(f"world: unknown kind {kind!r}; choose 'terrain' or 'cave'")
