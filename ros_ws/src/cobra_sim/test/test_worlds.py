import numpy as np
import pytest

from cobra_sim.params import ParamError
from cobra_sim.worlds import FREE, WALL, cave_layout, make_cave, make_terrain, terrain_names


def test_presets_T1_to_T8():
    assert terrain_names() == [f"T{i}" for i in range(1, 9)]


def test_terrain_is_16m_and_seeded():
    a, b, c = make_terrain("T2", 0), make_terrain("T2", 0), make_terrain("T2", 1)
    assert a.size == pytest.approx((16.0, 16.0))
    assert np.array_equal(a.heights, b.heights)
    assert not np.allclose(a.heights, c.heights)
    assert a.cell >= 2 * 0.05 - 1e-9     # cells no finer than the capsule diameter


def test_presets_have_their_character():
    t = {n: make_terrain(n, 0) for n in terrain_names()}
    rough = {n: float(np.std(np.diff(w.heights, n=2, axis=1))) for n, w in t.items()}  # curvature
    relief = {n: float(np.ptp(w.heights)) for n, w in t.items()}
    assert relief["T1"] < 0.05                          # smooth flat
    assert 0.1 < relief["T2"] < 0.3 and rough["T2"] > 100 * rough["T1"]      # low sharp ridges
    assert t["T3"].meta["tilt_deg"] >= 20 and t["T3"].meta["goal"] == "downhill"   # steep descent
    assert relief["T4"] < 0.15 and rough["T4"] > 10 * rough["T3"]            # fine roughness
    assert t["T5"].meta["goal"] == "downhill" and rough["T5"] > 10 * rough["T3"]   # ridges on a descent
    assert 0.3 < t["T6"].friction < 0.5 and relief["T6"] < 0.05              # medium-low friction, flat
    assert len({w.friction for w in t.values()}) >= 3


def test_held_out_T7_and_T8_are_patchworks_unlike_any_phase2_terrain():
    from cobra_sim.worlds import adaptation_terrain_names, patchwork_names, world_config
    cfg = world_config()
    combo = lambda p: (frozenset(p["level"]), frozenset(p.get("descent", [])), p["patch"])   # noqa: E731
    phase2 = {combo(cfg["adaptation_terrains"][n]) for n in adaptation_terrain_names()}
    curriculum = {f"T{i}" for i in range(1, 7)}
    for name in ("T7", "T8"):
        w = make_terrain(name, 100000)
        assert name in patchwork_names() and w.patches is not None
        assert set(w.patches.kinds) <= curriculum and len(w.patches.kinds) >= 3    # level and descents
        assert w.meta["goal"] == "downhill" and combo(cfg["terrains"][name]) not in phase2      # unseen


def test_bad_terrain_input():
    with pytest.raises(ParamError, match="unknown preset 'T9'"):
        make_terrain("T9")
    with pytest.raises(ParamError, match="terrain_seed"):
        make_terrain("T1", "3")
    with pytest.raises(ParamError, match="terrain_seed"):
        make_terrain("T1", -1)


def _connected(free):
    seen = np.zeros_like(free)
    start = tuple(np.argwhere(free)[0])
    stack = [start]
    seen[start] = True
    while stack:
        r, c = stack.pop()
        for nr, nc in ((r + 1, c), (r - 1, c), (r, c + 1), (r, c - 1)):
            if 0 <= nr < free.shape[0] and 0 <= nc < free.shape[1] and free[nr, nc] and not seen[nr, nc]:
                seen[nr, nc] = True
                stack.append((nr, nc))
    return seen.sum() == free.sum()


def test_cave_layouts():
    layouts = [cave_layout(s) for s in range(5)]
    for grid in layouts:
        assert grid.shape == (26, 39)                    # ceil(102/4) x ceil(155/4)
        free = grid == FREE
        assert set(np.unique(grid)) <= {FREE, WALL}
        assert free.mean() >= 0.35 and _connected(free)
        assert not free[0].any() and not free[-1].any() and not free[:, 0].any() and not free[:, -1].any()
    assert len({g.tobytes() for g in layouts}) == 5      # five different layouts


def test_cave_heightfield_and_blocks():
    cave = make_cave(1)
    assert cave.size == pytest.approx((155.0, 102.0))
    assert cave.origin == (0.0, 0.0) and cave.blocks.shape == (26, 39)
    r, c = np.argwhere(cave.blocks == FREE)[0]
    x, y = cave.block_center(r, c)
    rw, cw = np.argwhere(cave.blocks == WALL)[0]
    xw, yw = cave.block_center(rw, cw)
    assert cave.height_at(xw, yw) > cave.height_at(x, y) + 0.8   # walls stand above the floor
    # the last column of blocks is 3 m wide and the last row 2 m
    assert cave.block_center(25, 38) == pytest.approx((153.5, 101.0))
    sx, sy = cave.default_start()
    assert cave.blocks[cave.block_of(sx, sy)] == FREE


def test_traversability_grid_marks_walls_lethal_and_scores_the_floor():
    cave = make_cave(2)
    grid = cave.traversability_grid()
    assert (grid["width"], grid["height"], grid["resolution"]) == (310, 204, 0.5)
    data = np.asarray(grid["data"])
    assert data.shape == (204, 310) and data.min() >= 0 and data.max() == 100
    # cell (row, col) from (y, x); 8 cells per block: every wall block's cells are lethal
    walls = np.kron(cave.blocks[:25, :38] != FREE, np.ones((8, 8), bool))
    assert (data[:200, :304][walls] == 100).all()
    free = data[:200, :304][~walls]
    assert np.median(free) < 50           # most of the open floor is cheap to cross
    # steeper and rougher terrain costs more
    flat, hilly = make_terrain("T1").traversability_grid(), make_terrain("T5").traversability_grid()
    assert np.median(flat["data"]) < np.median(hilly["data"])


def test_slope_and_roughness_of_known_surfaces():
    from cobra_sim.traversability import score_cells
    ys, xs = np.mgrid[0:21, 0:21] * 0.1
    slope, rough = score_cells(np.tan(np.radians(20)) * xs, 0.1, 0.5)   # a 20 deg ramp
    assert slope.shape == (4, 4) and np.allclose(np.degrees(slope), 20) and np.allclose(rough, 0, atol=1e-12)
    bumps = 0.02 * ((-1.0) ** (np.add.outer(np.arange(21), np.arange(21))))
    slope, rough = score_cells(bumps, 0.1, 0.5)
    assert np.allclose(rough, 0.02, atol=2e-3)


def test_seed_ranges_are_disjoint_and_held_out():
    """worlds.yaml seeds: training and evaluation ranges of each kind do not overlap."""
    from cobra_sim.worlds import seed_list, seed_range
    for kind in ("terrain", "cave"):
        train, held = set(seed_list(f"{kind}_train")), set(seed_list(f"{kind}_eval"))
        assert train and held and not train & held
    assert seed_range("cave_eval") == (0, 4)            # the report's caves
    with pytest.raises(ParamError, match="unknown"):
        seed_range("terrain_test")


def test_stone_and_terrace_layers(draft_worlds):
    """A layer's ``threshold`` lays isolated mounds on flat ground; its ``step`` rounds the layer to
    terraces with risers ``step`` high."""
    from cobra_sim import worlds
    flat = {"amplitude": 0.25, "wavelength": 0.8, "octaves": 1, "ridged": False}
    draft_worlds({"X1": {"description": "stones", "friction": 1.0, "tilt_deg": 0.0,
                         "layers": [{**flat, "threshold": 0.6, "step": 0.1}]},
                  "X2": {"description": "smooth mounds", "friction": 1.0, "tilt_deg": 0.0,
                         "layers": [{**flat, "threshold": 0.6}]},
                  "X3": {"description": "the noise alone", "friction": 1.0, "tilt_deg": 0.0, "layers": [flat]}})
    stones, mounds, plain = (worlds.make_terrain(n, 2).heights for n in ("X1", "X2", "X3"))
    assert mounds.min() == 0.0 and 0.5 < (mounds == 0.0).mean() < 0.95 and mounds.max() <= 0.25
    assert np.allclose(stones / 0.1, np.round(stones / 0.1)) and set(np.unique(stones)) >= {0.0, 0.1}
    assert 0.5 < (stones == 0.0).mean() < 0.98 and stones.max() <= 0.2 + 1e-9   # flat ground between the stones
    assert plain.min() < -0.05                                  # without a threshold the noise goes both ways


@pytest.mark.parametrize("bad", [{"threshold": 1.0}, {"step": 0.0}, {"threshold": -0.1}])
def test_bad_stone_and_terrace_layers_are_refused(draft_worlds, bad):
    from cobra_common.yaml_config import ConfigError
    from cobra_sim import worlds
    layer = {"amplitude": 0.25, "wavelength": 0.8, "octaves": 1, "ridged": False, **bad}
    draft_worlds({"X4": {"description": "bad", "friction": 1.0, "tilt_deg": 0.0, "layers": [layer]}})
    with pytest.raises(ConfigError, match=f"X4.layers.0.{next(iter(bad))}"):
        worlds.make_terrain("X4", 0)
