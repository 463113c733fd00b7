import pytest
import yaml

from cobra_common.contract import robot_yaml
from cobra_sim.params import ParamError, load_robot_params, params_from_dict


def raw():
    return yaml.safe_load(robot_yaml().read_text())


def test_default_file_is_valid():
    p = load_robot_params()
    assert p.robot["n_links"] == 12 and p.n_joints == 11
    assert p.robot["length"] == pytest.approx(1.7)
    assert p.substeps == 5 and p.control_dt == pytest.approx(0.01)
    assert sum(p.joint_is_yaw()) == 6


@pytest.mark.parametrize("section,field,value,words", [
    ("robot", "torque_limit", 250.0, "robot.torque_limit"),
    ("robot", "link_radius", -0.1, "robot.link_radius"),
    ("robot", "n_links", 7.5, "robot.n_links"),
    ("robot", "first_joint_axis", "roll", "robot.first_joint_axis"),
    ("robot", "imu_site", [0, 0], "robot.imu_site"),
    ("tactile", "n_taxels", "many", "tactile.n_taxels"),
    ("simulation", "physics_dt", 0.5, "simulation.physics_dt"),
])
def test_bad_values_name_the_field(section, field, value, words):
    data = raw()
    data[section][field] = value
    with pytest.raises(ParamError, match=words.replace(".", r"\.")):
        params_from_dict(data)


def test_missing_field_and_section():
    data = raw()
    del data["robot"]["armature"]
    with pytest.raises(ParamError, match=r"missing field robot\.armature"):
        params_from_dict(data)
    data = raw()
    del data["tactile"]
    with pytest.raises(ParamError, match="missing section 'tactile'"):
        params_from_dict(data)


def test_unknown_field_is_refused():
    data = raw()
    data["robot"]["colour"] = "red"
    with pytest.raises(ParamError, match=r"robot\.colour"):
        params_from_dict(data)


def test_inconsistent_rates_are_refused():
    data = raw()
    data["simulation"]["control_rate"] = 130.0
    with pytest.raises(ParamError, match="control_rate"):
        params_from_dict(data)


def test_bad_files(tmp_path):
    with pytest.raises(ParamError, match="not found"):
        load_robot_params(tmp_path / "nope.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("robot: [unclosed")
    with pytest.raises(ParamError, match="not valid YAML"):
        load_robot_params(bad)
