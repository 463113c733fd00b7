"""Realtime mode: the stack runs against the wall clock; stale commands make the joints hold."""

import csv
import math
import os
import signal
import subprocess
import time

from conftest import ROOT
from test_stack import domain, start_stack

WS = ROOT / "ros_ws" / "install"


def wait_for_lines(*logs_and_lines, timeout: float = 90.0) -> None:
    """Until each (log file, line) pair shows the line, up to ``timeout`` s (a loaded machine
    starts the nodes slowly): an event, not a fixed time."""
    deadline = time.monotonic() + timeout
    while not all(line in path.read_text() for path, line in logs_and_lines):
        assert time.monotonic() < deadline, [(p.name, p.read_text()[-2000:]) for p, _ in logs_and_lines]
        time.sleep(0.25)


def test_realtime_stack_moves_the_robot(tmp_path):
    # The scripted gait, which reads the pose alone: a learned default also waits for /imu/data
    # and holds when it comes late, which on a loaded 2-core machine took a 6 s run's path
    # below 1 m once in three fresh-clone runs (session 16's note).
    proc = start_stack(tmp_path, "--mode", "realtime", "--rtf", 1.0, "--sim-time", 6, "--timeout", 180,
                       "--policy", "scripted_sidewinding", dom=domain(8))
    out, _ = proc.communicate(timeout=240)
    assert "sim time limit" in out, out
    rows = list(csv.DictReader(open(tmp_path / "trajectory.csv")))
    # The CoM's path, not its net displacement: in the first seconds the steered gait may go
    # one way and turn back while it learns which sign of omega goes left (net 0.15-2.8 m over
    # runs of this test, path 2.1-3.3 m; a held robot: ~0).
    path = sum(math.hypot(float(b["com_x"]) - float(a["com_x"]), float(b["com_y"]) - float(a["com_y"]))
               for a, b in zip(rows, rows[1:]))
    assert path > 1.0
    sim_log = (tmp_path / "logs" / "cobra_sim.log").read_text()
    assert "mode realtime" in sim_log


def test_stale_commands_hold_position(tmp_path):
    """The sim alone, in realtime mode: nobody commands, so it holds and says so once."""
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain(9)), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
    log = open(tmp_path / "sim.log", "w")
    sim = subprocess.Popen([str(WS / "cobra_sim" / "lib" / "cobra_sim" / "cobra_sim_node"), "--ros-args",
                            "-p", "mode:=realtime", "-p", "world:=terrain", "-p", "terrain:=T1"],
                           stdout=log, stderr=subprocess.STDOUT, env=env)
    try:
        wait_for_lines((tmp_path / "sim.log", "holding position"))
        time.sleep(3.0)                  # and it does not say so again
    finally:
        sim.send_signal(signal.SIGINT)
    assert sim.wait(timeout=20) == 0
    text = (tmp_path / "sim.log").read_text()
    assert text.count("holding position") == 1, text


def test_joint_ctrl_holds_posture_when_targets_go_stale(tmp_path):
    """Sim (realtime) + /joint_ctrl, no /local_nav: the controller holds the measured posture,
    says so once, and its commands keep the sim fed."""
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain(11)), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
    procs = []
    for name, exe, params in (("sim", "cobra_sim/lib/cobra_sim/cobra_sim_node",
                               ["mode:=realtime", "world:=terrain", "terrain:=T1"]),
                              ("ctrl", "cobra_joint_ctrl/lib/cobra_joint_ctrl/joint_ctrl_node",
                               ["lockstep:=false", "use_sim_time:=true"])):
        args = [str(WS / exe), "--ros-args"] + [x for p in params for x in ("-p", p)]
        procs.append(subprocess.Popen(args, stdout=open(tmp_path / f"{name}.log", "w"),
                                      stderr=subprocess.STDOUT, env=env))
    try:
        wait_for_lines((tmp_path / "ctrl.log", "/joint_targets stale: holding the measured posture"),
                       (tmp_path / "sim.log", "commands fresh again"))
        time.sleep(3.0)                  # and neither says so again
        for p in procs:
            p.send_signal(signal.SIGINT)
        assert [p.wait(timeout=20) for p in procs] == [0, 0]
    finally:
        for p in procs:                  # nothing outlives the test, even when it fails
            if p.poll() is None:
                p.kill()
                p.wait(timeout=10)
    ctrl = (tmp_path / "ctrl.log").read_text()
    sim = (tmp_path / "sim.log").read_text()
    assert ctrl.count("/joint_targets stale: holding the measured posture") == 1, ctrl
    assert "commands fresh again" in sim, sim
