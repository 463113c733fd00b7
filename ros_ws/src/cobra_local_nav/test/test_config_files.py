"""The shipped data files pass their schemas, and a typo in them is an error that names it."""

import pytest
import yaml

from cobra_common.yaml_config import ConfigError, check


def test_the_shipped_world_and_gait_files_pass_and_a_typo_in_them_does_not():
    from cobra_sim.resources import config_path
    from cobra_sim.worlds import _worlds_schema, world_config
    from cobra_local_nav.gaits import _gaits_schema, gait_names
    assert "T8" in world_config()["terrains"] and "sidewinding" in gait_names()
    worlds = yaml.safe_load(config_path("worlds.yaml").read_text())
    worlds["cave"]["wal_height"] = worlds["cave"].pop("wall_height")
    with pytest.raises(ConfigError, match=r"cave: (unknown key 'wal_height'|missing key 'wall_height')"):
        check(worlds, _worlds_schema(), "worlds.yaml")
    from cobra_local_nav.resources import config_path as nav_config
    gaits = yaml.safe_load(nav_config("gaits.yaml").read_text())
    gaits["gaits"]["sidewinding"]["omega"] = "fast"
    with pytest.raises(ConfigError, match="gaits.sidewinding.omega"):
        check(gaits, _gaits_schema(), "gaits.yaml")
