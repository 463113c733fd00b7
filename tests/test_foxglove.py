"""run_stack.py --foxglove end to end: a client written from the Foxglove WebSocket protocol
(cobra_viz.ws_client) watches a running stack; bad input (a port in use, a client that drops
mid-message) gives a clear message and leaves the stack running; --record keeps the scene."""

import os
import signal
import socket
import subprocess
import sys
import time

import numpy as np

from conftest import ROOT

STACK = [sys.executable, str(ROOT / "scripts" / "run_stack.py")]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def stack(tmp_path, *args, dom):
    env = dict(os.environ, ROS_DOMAIN_ID=str(dom))
    return subprocess.Popen([*STACK, "--out", str(tmp_path), "--quiet", "--domain-id", str(dom), *map(str, args)],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env, cwd=ROOT)


def connect(port, proc, timeout=120.0):
    from cobra_viz.ws_client import FoxgloveClient
    deadline = time.monotonic() + timeout
    while True:
        try:
            return FoxgloveClient(f"ws://127.0.0.1:{port}")
        except OSError:
            assert proc.poll() is None, proc.communicate()[0]
            assert time.monotonic() < deadline, "the live view never came up"
            time.sleep(0.2)


def test_a_protocol_client_sees_the_topics_and_a_scene_that_matches_odom(tmp_path):
    from cobra_sim.params import load_robot_params
    from cobra_viz import schemas
    from cobra_viz.scene import SCENE_TOPICS
    from cobra_bringup.stack_recorder import LIVE_TOPICS
    port = free_port()
    # --serve: the stack stays up (walking to a far goal) until the checks are done and SIGTERM ends it
    proc = stack(tmp_path, "--foxglove", port, "--serve", "--goal", "far", "--timeout", 300,
                 dom=1 + (int(os.environ["ROS_DOMAIN_ID"]) + 31) % 100)
    try:
        client = connect(port, proc)
        channels = client.wait_for_channels([*LIVE_TOPICS, *SCENE_TOPICS])
        for topic, kind in {**LIVE_TOPICS, **SCENE_TOPICS}.items():
            ch = channels[topic]
            assert (ch["encoding"], ch["schemaName"], ch["schemaEncoding"]) == ("cdr", kind, "ros2msg"), ch
        client.subscribe(["/scene/robot", "/scene/terrain", "/joint_states", "/odom"])
        got = client.messages({"/scene/robot": 30, "/scene/terrain": 1, "/joint_states": 20, "/odom": 300}, timeout=180)

        js = schemas.decode(got["/joint_states"][-1][1], "sensor_msgs/msg/JointState")
        assert list(js.name) == [f"joint_{i}" for i in range(1, 12)] and len(js.position) == 11
        terrain = schemas.decode(got["/scene/terrain"][0][1], "foxglove_msgs/msg/SceneUpdate").entities[0]
        assert terrain.frame_id == "map" and len(terrain.triangles[0].indices) > 10_000
        # the links' pose against /odom's CoM at the same sim time: a frame is stamped with the
        # /tactile it drew the body from, and /tactile (50 Hz) and /odom share a stamp every 0.1 s
        odom = {}
        for _, data in got["/odom"]:
            m = schemas.decode(data, "nav_msgs/msg/Odometry")
            odom[(m.header.stamp.sec, m.header.stamp.nanosec)] = m.pose.pose.position
        masses = np.array(load_robot_params().link_masses())
        checked = 0
        for _, data in got["/scene/robot"]:
            entities = {e.id: e for e in schemas.decode(data, "foxglove_msgs/msg/SceneUpdate").entities}
            robot = entities["robot"]
            assert len(entities["taxels"].spheres) == 207 and len(robot.cylinders) == 12
            key = (robot.timestamp.sec, robot.timestamp.nanosec)
            if key in odom:
                centres = np.array([[c.pose.position.x, c.pose.position.y, c.pose.position.z] for c in robot.cylinders])
                com = masses @ centres / masses.sum()
                p = odom[key]
                assert np.linalg.norm(com - [p.x, p.y, p.z]) < 0.01, (com, p)
                checked += 1
        assert checked >= 1

        # a client that drops mid-message (half a frame header, then the socket closed)
        rude = connect(port, proc)
        rude.ws.socket.sendall(b"\x81\xfe\x01")
        rude.ws.socket.close()
        # the stack goes on: a new client is served, and the old one still is
        again = connect(port, proc)
        again.wait_for_channels(["/odom"])
        again.subscribe(["/odom"])
        assert len(again.messages({"/odom": 10}, timeout=60)["/odom"]) >= 10
        assert len(client.messages({"/odom": 10}, timeout=60)["/odom"]) >= 10
        assert proc.poll() is None
        client.close()
        again.close()
        proc.send_signal(signal.SIGTERM)
        out, _ = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == 0 and "SIGTERM" in out, out
    assert f"foxglove: live view on ws://127.0.0.1:{port}" in out
    assert "Traceback" not in out, out


def test_a_port_in_use_is_refused_before_any_node_starts(tmp_path):
    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen()
        port = busy.getsockname()[1]
        proc = stack(tmp_path, "--foxglove", port, "--sim-time", 5, dom=1 + (int(os.environ["ROS_DOMAIN_ID"]) + 32) % 100)
        out, _ = proc.communicate(timeout=120)
    assert proc.returncode == 2, out
    assert f"--foxglove: cannot serve on 127.0.0.1:{port}" in out and "Give another: --foxglove PORT" in out, out
    assert "Traceback" not in out and "started /" not in out, out
