"""Patchwork terrains (cobra_sim.patchwork): square patches of curriculum terrains, descending
stripes, continuous heights, and one heightfield geom per patch with its kind's friction; cave
floors with patches."""

import math

import mujoco
import numpy as np
import pytest

from cobra_common.yaml_config import ConfigError
from cobra_sim import worlds
from cobra_sim.params import ParamError

MIXED = {"description": "level T1 and T6, T3 descents", "patch": 2.0, "level": ["T1", "T6"], "descent": ["T3"],
         "descent_fraction": 0.5, "goal": "downhill"}


@pytest.fixture
def phase2(draft_worlds):
    """A draft worlds.yaml whose adaptation_terrains are the given presets."""
    return lambda presets: draft_worlds({}, presets)


def test_a_patchwork_is_seeded_continuous_and_descends_down_its_axis(phase2):
    phase2({"X1": MIXED})
    a, b, c = (worlds.make_terrain("X1", s) for s in (3, 3, 4))
    assert np.array_equal(a.heights, b.heights) and not np.array_equal(a.heights, c.heights)
    p = a.patches
    assert a.size == pytest.approx((16.0, 16.0)) and p.grid.shape == (8, 8) and set(p.kinds) == {"T1", "T6", "T3"}
    assert p.friction[p.kinds.index("T6")] == pytest.approx(0.4)
    # no cliffs: neighbouring samples differ by at most the steepest slope over a cell, plus the noise
    steep = math.tan(math.radians(25.0)) * a.cell
    assert max(np.abs(np.diff(a.heights, axis=0)).max(), np.abs(np.diff(a.heights, axis=1)).max()) < steep + 0.05
    # the downhill direction (opposite meta's tilt_direction, as on a tilted terrain) goes down
    down = a.meta["tilt_direction"] + math.pi
    ahead = [a.height_at(6 * math.cos(down), 6 * math.sin(down)), a.height_at(0.0, 0.0),
             a.height_at(-6 * math.cos(down), -6 * math.sin(down))]
    assert a.meta["goal"] == "downhill" and ahead[0] < ahead[1] < ahead[2]
    # a descending stripe is one kind all along it; the stripes run across the downhill axis
    along_x = abs(math.cos(down)) < 0.5                      # downhill along y: stripes are rows
    stripes = p.grid if along_x else p.grid.T
    descending = [s for s in stripes if (s == p.kinds.index("T3")).any()]
    assert descending and all((s == s[0]).all() for s in descending)
    assert len(descending) == a.meta["stripes_descending"]


def test_the_model_has_a_heightfield_per_patch_with_its_kinds_friction(phase2):
    from cobra_sim.model import build_model
    from cobra_sim.params import load_robot_params
    phase2({"X1": MIXED})
    world = worlds.make_terrain("X1", 5)
    model, info, _ = build_model(load_robot_params(), world)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    fields = [g for g in range(model.ngeom) if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_HFIELD]
    assert len(fields) == world.patches.grid.size and info.terrain_geom_id in fields
    rng = np.random.default_rng(0)
    geom = np.zeros(1, np.int32)
    for x, y in rng.uniform(-7.5, 7.5, size=(20, 2)):
        top = np.array([x, y, world.heights.max() + 5.0])
        dist = mujoco.mj_ray(model, data, top, np.array([0.0, 0.0, -1.0]), None, 1, -1, geom)
        assert top[2] - dist == pytest.approx(world.height_at(x, y), abs=0.02)      # the same ground
        kind = world.patches.kinds.index(world.patches.kind_at(x, y))
        assert model.geom_friction[geom[0], 0] == pytest.approx(world.patches.friction[kind])


def test_a_patchwork_that_does_not_fit_is_refused(phase2):
    phase2({"X1": {**MIXED, "level": ["T9"]}})
    with pytest.raises(ParamError, match="curriculum terrains"):
        worlds.make_terrain("X1")
    phase2({"X1": {**MIXED, "patch": 3.0}})
    with pytest.raises(ParamError, match="divide the field"):
        worlds.make_terrain("X1")
    phase2({"X1": {**MIXED, "descent": ["T1"]}})
    with pytest.raises(ParamError, match="tilt_deg"):
        worlds.make_terrain("X1")
    phase2({"X1": MIXED, "X2": {**MIXED, "level": ["T1", "X1"]}})
    with pytest.raises(ParamError, match="curriculum terrains"):
        worlds.make_terrain("X2")            # a phase-2 patchwork is no curriculum kind
    phase2({"X1": {**MIXED, "level": ["T1", "T7"]}})
    with pytest.raises(ParamError, match=r"\['T7'\] are patchworks themselves"):
        worlds.make_terrain("X1")            # nor is a held-out one
    phase2({"X1": {**MIXED, "frction": 0.5}})
    with pytest.raises(ConfigError, match="frction"):
        worlds.make_terrain("X1")


def test_alternating_stripes_descend_every_other_one(phase2):
    phase2({"X1": {**MIXED, "alternate": True}})
    for seed in (0, 1, 2):
        world = worlds.make_terrain("X1", seed)
        p, down = world.patches, world.meta["tilt_direction"] + math.pi
        stripes = p.grid if abs(math.cos(down)) < 0.5 else p.grid.T
        falls = [bool((s == p.kinds.index("T3")).all()) for s in stripes]
        assert falls[::2] == [falls[0]] * 4 and falls[1::2] == [not falls[0]] * 4


CAVE_PATCHES = {"patch": 4.0, "level": ["T1", "T2", "T6"], "blend": 0.4}


def test_a_cave_floor_with_patches_keeps_its_layout_and_floor_and_adds_each_kinds_texture(draft_worlds):
    plain = worlds.make_cave(3)
    draft_worlds({}, cave={"patches": CAVE_PATCHES})
    a, b = worlds.make_cave(3), worlds.make_cave(3)
    assert np.array_equal(a.heights, b.heights) and np.array_equal(a.patches.grid, b.patches.grid)
    assert plain.patches is None and np.array_equal(a.blocks, plain.blocks)
    p = a.patches
    assert p.grid.shape == (26, 39) and p.origin == (0.0, 0.0) and p.kinds == ("T1", "T2", "T6")
    assert set(np.unique(p.grid)) == {0, 1, 2} and p.friction == pytest.approx((1.0, 0.9, 0.4))
    # the texture is the kind's own: T2's ridges (0.08 m) stand out of the plain floor, T1 (0.01 m) hardly
    texture = a.heights - plain.heights
    for kind, lo, hi in (("T1", 0.0, 0.03), ("T2", 0.05, 0.2)):
        r, c = np.argwhere(p.grid == p.kinds.index(kind))[len(p.grid) // 2]
        inner = texture[r * 40 + 8:(r + 1) * 40 - 8, c * 40 + 8:(c + 1) * 40 - 8]     # away from the blended border
        assert lo <= np.ptp(inner) <= hi, kind
    # the kind under a point, the last row and column cut short by the cave's edge
    assert p.kind_at(154.9, 101.9) == p.kinds[p.grid[25, 38]] and p.kind_at(1.0, 5.0) == p.kinds[p.grid[1, 0]]


def test_a_patched_cave_has_a_heightfield_per_patch_with_its_kinds_friction(draft_worlds):
    from cobra_sim.model import build_model
    from cobra_sim.params import load_robot_params
    draft_worlds({}, cave={"patches": CAVE_PATCHES})
    world = worlds.make_cave(1)
    model, info, _ = build_model(load_robot_params(), world)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    fields = [g for g in range(model.ngeom) if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_HFIELD]
    assert len(fields) == world.patches.grid.size and info.terrain_geom_id in fields
    geom = np.zeros(1, np.int32)
    for x, y in np.random.default_rng(1).uniform((0.2, 0.2), (154.8, 101.8), size=(20, 2)):
        top = np.array([x, y, world.heights.max() + 5.0])
        dist = mujoco.mj_ray(model, data, top, np.array([0.0, 0.0, -1.0]), None, 1, -1, geom)
        assert top[2] - dist == pytest.approx(world.height_at(x, y), abs=0.02)
        kind = world.patches.kinds.index(world.patches.kind_at(x, y))
        assert model.geom_friction[geom[0], 0] == pytest.approx(world.patches.friction[kind])


def test_a_cave_floor_with_descents_falls_along_x_column_by_column(draft_worlds):
    plain = worlds.make_cave(2)
    draft_worlds({}, cave={"patches": {**CAVE_PATCHES, "descent": ["T3"], "alternate": True}})
    cave = worlds.make_cave(2)
    p = cave.patches
    columns = [p.grid[:, c] for c in range(p.grid.shape[1])]
    falls = [bool((col == p.kinds.index("T3")).all()) for col in columns]
    assert falls[::2] == [falls[0]] * 20 and falls[1::2] == [not falls[0]] * 19
    assert cave.meta["stripes_descending"] == sum(falls) and cave.meta["tilt_deg"] == 25.0
    # the texture's profile along x: a descending column falls by tan(25 deg) a metre, a level one not
    profile = (cave.heights - plain.heights).mean(axis=0)
    drop = np.diff(profile[::40])                       # one value per 4 m column
    for c, fell in enumerate(falls[:-1]):
        assert (drop[c] < -4 * math.tan(math.radians(25.0)) + 0.3) if fell else abs(drop[c]) < 0.3, c
    assert np.array_equal(cave.blocks, plain.blocks)
    # tilt_deg: every descent at that slope in place of its kind's, the same columns
    draft_worlds({}, cave={"patches": {**CAVE_PATCHES, "descent": ["T3"], "alternate": True, "tilt_deg": 12.0}})
    gentle = worlds.make_cave(2)
    assert np.array_equal(gentle.patches.grid, p.grid) and gentle.meta["tilt_deg"] == 12.0
    drop = np.diff((gentle.heights - plain.heights).mean(axis=0)[::40])
    fell = [c for c, f in enumerate(falls[:-1]) if f]
    assert np.allclose(drop[fell], -4 * math.tan(math.radians(12.0)), atol=0.3)


def test_cave_patches_that_do_not_fit_are_refused(draft_worlds):
    draft_worlds({}, cave={"patches": {**CAVE_PATCHES, "level": ["T1", "T9"]}})
    with pytest.raises(ParamError, match="curriculum terrains"):
        worlds.make_cave(0)
    draft_worlds({}, cave={"patches": {**CAVE_PATCHES, "patch": 0.25}})
    with pytest.raises(ParamError, match="whole number of cells"):
        worlds.make_cave(0)
    draft_worlds({}, cave={"patches": {**CAVE_PATCHES, "descent": ["T1"]}})
    with pytest.raises(ParamError, match="tilt_deg"):
        worlds.make_cave(0)
    draft_worlds({}, cave={"patches": {**CAVE_PATCHES, "kinds": ["T1"]}})
    with pytest.raises(ConfigError, match="kinds"):
        worlds.make_cave(0)
