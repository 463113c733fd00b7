import mujoco
import numpy as np
import pytest

from cobra_sim.core import CobraSim
from cobra_sim.tactile import TaxelLayout


def test_layout_207_in_rings():
    lay = TaxelLayout.build(207, 9, 12, 1.7, 0.05)
    assert lay.n_taxels == 207 and lay.ring.max() == 22          # 23 rings of 9
    per_link = np.bincount(lay.link, minlength=12)
    assert set(per_link.tolist()) <= {9, 18} and per_link.sum() == 207
    assert np.all(np.abs(lay.axial) <= 1.7 / 12 / 2 + 1e-9)      # every ring sits on its link
    table = lay.table()
    assert table[0] == (0, 0, 0, 0.0) and table[-1][1] == 11
    angles = lay.angle[lay.ring == 5]
    assert np.allclose(np.diff(angles), 2 * np.pi / 9)


@pytest.mark.parametrize("n", [0, 1, 50, 100, 150, 200])
def test_layout_other_counts(n):
    lay = TaxelLayout.build(n, 9, 12, 1.7, 0.05)
    assert lay.n_taxels == n
    if n:
        assert lay.link.min() >= 0 and lay.link.max() <= 11


@pytest.fixture
def resting(flat_world):
    sim = CobraSim(flat_world)
    for _ in range(100):
        sim.step(np.zeros(11))
    return sim


def test_normal_forces_match_mujoco(resting):
    sim = resting
    ours = sim.skin.contact_normal_forces(sim.data)
    ref = []
    for i in range(sim.data.ncon):
        out = np.zeros(6)
        mujoco.mj_contactForce(sim.model, sim.data, i, out)
        ref.append(out[0])
    assert sim.data.ncon > 0 and np.allclose(ours, ref)


def test_reading_conserves_force_and_weight(resting):
    sim = resting
    reading = sim.tactile()
    assert reading.shape == (207,) and np.all(reading >= 0)
    assert reading.sum() == pytest.approx(sim.skin.contact_normal_forces(sim.data).sum())
    weight = sim.model.body_mass[sim.info.link_body_ids].sum() * 9.81
    assert reading.sum() == pytest.approx(weight, rel=0.05)       # at rest: the skin carries the robot


def test_resting_robot_presses_its_underside(resting):
    sim = resting
    reading = sim.tactile()
    world_z = sim.taxel_positions()[:, 2]
    low = world_z < np.median(world_z)
    assert reading[low].sum() > 0.95 * reading.sum()


def test_positions_on_shell(resting):
    sim = resting
    pos = sim.taxel_positions()
    centres = sim.data.xpos[sim.info.link_body_ids][sim.layout.link]
    assert np.allclose(np.linalg.norm(pos - centres, axis=1) ** 2,
                       sim.layout.axial ** 2 + 0.05 ** 2)


def test_no_contact_reads_zero(flat_world):
    sim = CobraSim(flat_world)
    sim.reset(0, 0, 0)
    sim.data.qpos[2] += 1.0            # lift it clear of the ground
    mujoco.mj_forward(sim.model, sim.data)
    assert np.all(sim.tactile() == 0)
