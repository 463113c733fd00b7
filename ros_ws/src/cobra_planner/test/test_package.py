"""The package as installed: its node's entry point, its parameters file and its dependencies."""

import importlib
from pathlib import Path

import yaml

PACKAGE = Path(__file__).resolve().parents[1]


def test_the_node_is_an_entry_point_and_its_parameters_are_the_nodes():
    setup = (PACKAGE / "setup.py").read_text()
    assert "planner_node = cobra_planner.planner_node:main" in setup
    params = yaml.safe_load((PACKAGE / "config" / "planner.yaml").read_text())["planner"]["ros__parameters"]
    node = importlib.import_module("cobra_planner.planner_node")
    declared = set(node.PARAMETERS) | set(node.NODE_PARAMETERS) | {"use_sim_time"}
    assert params and set(params) <= declared, set(params) - declared      # every key is one the node declares


def test_package_xml_declares_what_the_code_imports():
    xml = (PACKAGE / "package.xml").read_text()
    assert "<package format=\"3\">" in xml
    for dep in ("rclpy", "nav_msgs", "geometry_msgs", "diagnostic_msgs", "cobra_common"):
        assert f">{dep}<" in xml, dep
