"""Each scripted gait of Fig. 2 moves the robot; terrains T1-T6 do not share one best gait."""

import pytest

from cobra_local_nav.gaits import gait_names
from cobra_local_nav.open_loop import GaitRunner, speed
from cobra_sim.core import CobraSim
from cobra_sim.worlds import make_terrain

BODY_LENGTH = 1.7


@pytest.mark.parametrize("gait", ["sidewinding", "lateral_rolling", "helical_rolling", "tumbling"])
def test_gait_moves_on_flat_ground(flat_world, gait):
    log = GaitRunner(CobraSim(flat_world), gait).run(8.0, tactile=False)
    v = speed(log)
    print(f"{gait}: {v:.3f} m/s = {v / BODY_LENGTH:.3f} body lengths/s")
    assert v > 0.05


def test_sidewinding_beats_the_sketch_speed(flat_world):
    v = speed(GaitRunner(CobraSim(flat_world), "sidewinding").run(8.0, tactile=False))
    assert v >= 0.15 * 2        # the sketch reached 0.15 m/s; we aim higher


def test_no_single_gait_is_best_on_all_curriculum_terrains():
    best = {}
    for terrain in [f"T{i}" for i in range(1, 7)]:
        speeds = {g: speed(GaitRunner(CobraSim(make_terrain(terrain, 0)), g).run(6.0, tactile=False))
                  for g in gait_names()}
        best[terrain] = max(speeds, key=speeds.get)
        print(terrain, {g: round(v, 3) for g, v in speeds.items()})
    assert len(set(best.values())) >= 2, best
