"""The ROS 2 stack end to end: run_stack.py starts the four nodes; probes check the contract."""

import csv
import json
import math
import os
import re
import signal
import subprocess
import sys
import time

import pytest

from conftest import ROOT, changes

STACK = [sys.executable, str(ROOT / "scripts" / "run_stack.py")]
# The default lockstep run's first 5 s (cave 0, the default goal and policy), recorded by
# run_stack.py. On the machine that recorded it the run gives these rows to the bit (the check
# that a refactor changed nothing, docs/layout.md); another CPU's last-bit differences may grow
# in a chaotic run, so the test allows 1 cm of CoM.
RECORDED = ROOT / "tests" / "data" / "default_lockstep_5s.csv"


def domain(offset: int) -> int:
    return 1 + (int(os.environ["ROS_DOMAIN_ID"]) + offset) % 100


def short_goal(cave_seed=0):
    """The centre of a free block next to the start block."""
    from cobra_sim.worlds import make_cave
    world = make_cave(cave_seed)
    r, c = world.block_of(*world.default_start())
    for dr, dc in ((0, 1), (0, -1), (1, 0), (-1, 0)):
        if world.blocks[r + dr, c + dc] == 0:
            return world.block_center(r + dr, c + dc)
    raise AssertionError("start block has no free neighbour")


def start_stack(tmp_path, *args, dom):
    env = dict(os.environ, ROS_DOMAIN_ID=str(dom))
    return subprocess.Popen([*STACK, "--out", str(tmp_path), "--quiet", "--domain-id", str(dom), *map(str, args)],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env, cwd=ROOT)


def child_pids(text):
    return [int(p) for p in re.findall(r"started /\w+ \(pid (\d+)\)", text)]


def alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    with open(f"/proc/{pid}/stat") as f:           # a zombie is gone for our purposes
        return f.read().split()[2] != "Z"


def test_run_stack_reaches_a_short_goal(tmp_path):
    gx, gy = short_goal()
    proc = start_stack(tmp_path, "--goal", gx, gy, "--timeout", 240, dom=domain(1))
    out, _ = proc.communicate(timeout=300)
    assert proc.returncode == 0, out
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["success"] and summary["reason"] == "goal reached" and summary["path_m"] > 1.0
    rows = list(csv.DictReader(open(tmp_path / "trajectory.csv")))
    assert len(rows) > 10 and math.hypot(float(rows[-1]["com_x"]) - gx, float(rows[-1]["com_y"]) - gy) < 1.0
    assert (tmp_path / "run.png").stat().st_size > 10_000


def test_lockstep_is_deterministic(tmp_path):
    runs = []
    for k in range(2):
        proc = start_stack(tmp_path / f"run{k}", "--sim-time", 5, "--timeout", 120, dom=domain(2 + k))
        out, _ = proc.communicate(timeout=200)
        assert "sim time limit" in out, out
        rows = list(csv.reader(open(tmp_path / f"run{k}" / "trajectory.csv")))[1:]
        runs.append({r[0]: r for r in rows})             # sim time -> the whole row, as written
        assert json.loads((tmp_path / f"run{k}" / "summary.json").read_text())["path_m"] > 0.5   # it moved
    # Each run stops when run_stack sees 5 s of sim time, so one may hold a row more than the other.
    common = sorted(set(runs[0]) & set(runs[1]), key=float)
    assert len(common) >= 40 and max(len(r) for r in runs) - len(common) <= 1   # 10 Hz over 5 s
    assert [runs[0][t][:5] for t in common] == [runs[1][t][:5] for t in common]  # time, CoM, yaw: every row
    for column in range(5, 9):  # waypoint x, y, its number, the gait selection: the same values in turn
        assert changes(runs[0], common, column) == changes(runs[1], common, column), column
    # And the same run as before: the default lockstep run's first 5 s, recorded (tests/data).
    recorded = {r[0]: r for r in list(csv.reader(open(RECORDED)))[1:]}
    assert set(common) <= set(recorded), sorted(set(common) - set(recorded))
    ours, theirs = [runs[0][t] for t in common], [recorded[t] for t in common]
    for column in range(5, 9):                                  # the waypoints and gait selection
        assert changes(runs[0], common, column) == changes(recorded, common, column), column
    gap = max(math.hypot(float(a[1]) - float(b[1]), float(a[2]) - float(b[2])) for a, b in zip(ours, theirs))
    assert gap <= 0.01, (f"the default lockstep run is {gap:.4f} m from {RECORDED.name}: its behaviour changed "
                         f"(if that is meant: python3 scripts/run_stack.py --sim-time 5 --out DIR, and copy the "
                         f"first 51 rows of DIR/trajectory.csv there)")


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_ctrl_c_leaves_no_process(tmp_path, sig):
    proc = start_stack(tmp_path, "--timeout", 120, dom=domain(4 if sig == signal.SIGINT else 6))
    text = ""
    deadline = time.monotonic() + 60
    while len(child_pids(text)) < 4 and time.monotonic() < deadline:
        text += proc.stdout.readline()
    pids = child_pids(text)
    assert len(pids) == 4, text
    time.sleep(4)
    proc.send_signal(sig)
    rest, _ = proc.communicate(timeout=60)
    assert proc.returncode != 0                        # stopped before the goal
    assert not [p for p in pids if alive(p)]
    assert (tmp_path / "summary.json").exists()


def test_a_killed_child_is_reported(tmp_path):
    proc = start_stack(tmp_path, "--timeout", 120, dom=domain(5))
    text = ""
    deadline = time.monotonic() + 60
    while "started /local_nav" not in text and time.monotonic() < deadline:
        text += proc.stdout.readline()
    nav_pid = int(re.search(r"started /local_nav \(pid (\d+)\)", text).group(1))
    time.sleep(3)
    os.kill(nav_pid, signal.SIGKILL)
    rest, _ = proc.communicate(timeout=60)
    assert proc.returncode != 0
    assert "/local_nav died" in rest and "last lines of /local_nav" in rest
    assert not [p for p in child_pids(text) if alive(p)]


def test_record_writes_every_contract_topic_and_the_scene(tmp_path):
    from rosbags.rosbag2 import Reader
    proc = start_stack(tmp_path, "--record", "--sim-time", 3, "--timeout", 120, dom=domain(7))
    out, _ = proc.communicate(timeout=200)
    assert "recorded" in out, out
    with Reader(tmp_path / "bag") as reader:
        topics = {c.topic: c.msgtype for c in reader.connections}
        counts = {c.topic: c.msgcount for c in reader.connections}
    from cobra_bringup.stack_runner import CONTRACT_TOPICS
    from cobra_viz.scene import SCENE_TOPICS
    assert topics == {**CONTRACT_TOPICS, **SCENE_TOPICS}
    assert not [t for t in topics if counts[t] == 0], counts          # names the empty ones
    assert counts["/joint_states"] >= 250            # 100 Hz over 3 s of sim time
    # a stock MCAP reader (the mcap package) finds the scene with its schema, and it decodes
    from mcap.reader import make_reader
    from cobra_viz import schemas
    (bag_file,) = (tmp_path / "bag").glob("*.mcap")
    with open(bag_file, "rb") as f:
        scene = [(schema, message) for schema, channel, message in make_reader(f).iter_messages(topics=["/scene/robot"])]
    assert scene and scene[0][0].name == "foxglove_msgs/msg/SceneUpdate" and scene[0][0].encoding == "ros2msg"
    entities = {e.id: e for e in schemas.decode(scene[-1][1].data, "foxglove_msgs/msg/SceneUpdate").entities}
    assert len(entities["taxels"].spheres) == 207 and len(entities["robot"].cylinders) == 12
