"""The Foxglove layout in config/: every panel it places is configured, and every topic it
shows is one the live view advertises."""

import json
import re
from pathlib import Path

from cobra_viz.scene import SCENE_TOPICS

LAYOUT = Path(__file__).resolve().parents[1] / "config" / "foxglove_layout.json"
# what run_stack.py --foxglove advertises (cobra_bringup.stack_recorder LIVE_TOPICS): the contract
# topics of BRIEF §3 and /diagnostics
LIVE = {"/clock", "/joint_states", "/imu/data", "/tactile", "/odom", "/map", "/goal_pose", "/plan", "/waypoint",
        "/navigation/status", "/joint_targets", "/joint_commands", "/local_nav/gait_selection", "/diagnostics"}


def panels(node):
    if isinstance(node, str):
        return [node]
    return panels(node["first"]) + panels(node["second"])


def test_every_panel_is_configured_and_shows_an_advertised_topic():
    layout = json.loads(LAYOUT.read_text())
    placed = panels(layout["layout"])
    assert sorted(placed) == sorted(layout["configById"])
    assert {p.split("!")[0] for p in placed} >= {"3D", "Plot", "Image", "DiagnosticSummary"}
    text = json.dumps(layout["configById"])
    shown = {m.rstrip(".") for m in re.findall(r'"(/[a-z_/]+)[."\[]', text)}
    assert shown and shown <= LIVE | set(SCENE_TOPICS), shown - LIVE - set(SCENE_TOPICS)
    assert {"/scene/robot", "/scene/terrain", "/scene/tactile_image", "/diagnostics", "/joint_states",
            "/joint_targets"} <= shown
