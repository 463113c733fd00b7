"""The contract is read from the robot model, not typed again."""

import math

import pytest
import yaml

from cobra_common import contract


def test_the_counts_and_names_come_from_robot_yaml():
    data = yaml.safe_load(contract.robot_yaml().read_text())
    assert contract.N_LINKS == data["robot"]["n_links"] and contract.N_JOINTS == contract.N_LINKS - 1
    assert contract.N_TAXELS == data["tactile"]["n_taxels"]
    assert contract.JOINT_NAMES == [f"joint_{j}" for j in range(1, contract.N_JOINTS + 1)]
    assert contract.JOINT_NAMES[0] == "joint_1" and contract.joint_name(contract.N_JOINTS - 1) == contract.JOINT_NAMES[-1]


def test_another_model_gives_another_contract(tmp_path):
    data = yaml.safe_load(contract.robot_yaml().read_text())
    data["robot"]["n_links"], data["tactile"]["n_taxels"] = 8, 63
    path = tmp_path / "robot.yaml"
    path.write_text(yaml.safe_dump(data))
    assert contract._counts(path) == (8, 63)
    assert contract.joint_names(7)[-1] == "joint_7"


@pytest.mark.parametrize("links, taxels, match", [(1, 207, "n_links"), (12, -1, "n_taxels"), (12.0, 207, "n_links"),
                                                  (True, 207, "n_links")])
def test_a_bad_count_is_a_clear_error(tmp_path, links, taxels, match):
    path = tmp_path / "robot.yaml"
    path.write_text(yaml.safe_dump({"robot": {"n_links": links}, "tactile": {"n_taxels": taxels}}))
    with pytest.raises(ValueError, match=match):
        contract._counts(path)
    path.write_text(yaml.safe_dump({"robot": {}}))
    with pytest.raises(ValueError, match="missing"):
        contract._counts(path)


@pytest.mark.parametrize("yaw", [0.0, 0.3, -1.2, math.pi - 1e-9, -math.pi + 1e-9])
def test_yaw_of_a_rotation_about_z(yaw):
    w, z = math.cos(yaw / 2), math.sin(yaw / 2)
    assert contract.yaw_from_quaternion(w, 0.0, 0.0, z) == pytest.approx(yaw, abs=1e-12)


def test_yaw_ignores_roll_and_pitch():
    roll, pitch, yaw = 0.2, -0.3, 1.1                  # ZYX: q = qz(yaw) qy(pitch) qx(roll)
    cr, sr, cp, sp, cy, sy = (f(a / 2) for a in (roll, pitch, yaw) for f in (math.cos, math.sin))
    w = cy * cp * cr + sy * sp * sr
    x = cy * cp * sr - sy * sp * cr
    y = cy * sp * cr + sy * cp * sr
    z = sy * cp * cr - cy * sp * sr

    class Q:
        pass
    q = Q()
    q.w, q.x, q.y, q.z = w, x, y, z
    assert contract.yaw_of(q) == pytest.approx(yaw, abs=1e-12)
