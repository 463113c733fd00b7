import mujoco
import numpy as np
import pytest

from cobra_sim.model import build_model
from cobra_sim.params import load_robot_params
from cobra_sim.worlds import make_terrain


@pytest.fixture(scope="module")
def built():
    return build_model(load_robot_params(), make_terrain("T1", 0))


def test_chain_structure(built):
    model, info, _ = built
    hinges = [j for j in range(model.njnt) if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE]
    assert len(info.link_body_ids) == 12 and len(hinges) == 11
    axes = model.jnt_axis[hinges]
    yaw = np.all(np.isclose(axes, [0, 0, 1]), axis=1)
    pitch = np.all(np.isclose(axes, [0, 1, 0]), axis=1)
    assert yaw.sum() == 6 and pitch.sum() == 5
    assert np.all(yaw[0::2]) and np.all(pitch[1::2])        # alternating, yaw first
    assert [model.joint(j).name for j in hinges] == [f"joint_{i}" for i in range(1, 12)]


def test_length_mass_and_limits(built):
    model, info, _ = built
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    head, tail = data.xpos[info.link_body_ids[0]], data.xpos[info.link_body_ids[-1]]
    p = load_robot_params()
    tip_to_tip = np.linalg.norm(head - tail) + p.link_length
    assert tip_to_tip == pytest.approx(1.7, abs=1e-6)
    assert model.body_mass[info.link_body_ids].sum() == pytest.approx(6.8)
    assert np.allclose(model.jnt_range[1:], [[-np.pi / 2, np.pi / 2]] * 11, atol=1e-4)  # radians
    assert np.all(model.body_inertia[info.link_body_ids] > 0)


def test_effort_actuators(built):
    model, _, _ = built
    assert model.nu == 11
    assert np.all(model.actuator_biastype == mujoco.mjtBias.mjBIAS_NONE)   # no built-in servo
    assert np.allclose(model.actuator_gainprm[:, 0], 1.0)
    assert np.allclose(model.actuator_ctrlrange, [[-10.0, 10.0]] * 11)


def test_imu_site_in_head(built):
    model, info, _ = built
    assert model.site_bodyid[info.imu_site_id] == info.link_body_ids[0]
    names = [model.sensor(i).name for i in range(model.nsensor)]
    assert names == ["imu_orientation", "imu_gyro", "imu_accel"]


def test_touch_reference_variant():
    model, info, _ = build_model(load_robot_params(), make_terrain("T1", 0), touch_reference=True)
    assert info.n_touch == 207 and model.nsite == 1 + 207


def test_the_model_is_the_contract(built):
    from cobra_common.contract import JOINT_NAMES, N_TAXELS
    from cobra_sim.tactile import TaxelLayout
    model, _, _ = built
    hinges = [j for j in range(model.njnt) if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE]
    assert [model.joint(j).name for j in hinges] == JOINT_NAMES
    assert TaxelLayout.from_params(load_robot_params()).n_taxels == N_TAXELS
