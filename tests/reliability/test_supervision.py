"""run_stack.py as a supervisor: restarts with --restart-policy restart, a clean end when the
sim dies, no orphans even when it is SIGKILLed, and a run folder that survives the kill."""

import csv
import json
import os
import re
import signal
import subprocess
import sys
import time

from harness import ROOT, domain

STACK = [sys.executable, str(ROOT / "scripts" / "run_stack.py")]


def start(out, *args, dom):
    env = dict(os.environ, ROS_DOMAIN_ID=str(dom))
    return subprocess.Popen([*STACK, "--out", str(out), "--quiet", "--domain-id", str(dom), *map(str, args)],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env, cwd=ROOT)


def read_until(proc, pattern, timeout=90):
    text, end = "", time.monotonic() + timeout
    while not re.search(pattern, text) and time.monotonic() < end and proc.poll() is None:
        text += proc.stdout.readline()
    return text


def pids(text):
    return {name: int(pid) for name, pid in re.findall(r"started /(\w+) \(pid (\d+)\)", text)}


def alive(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except FileNotFoundError:
        return False


def sim_time_in(out) -> float:
    rows = list(csv.DictReader(open(out / "trajectory.csv")))
    return float(rows[-1]["time"]) if rows else 0.0


def test_sigkill_of_run_stack_leaves_no_node_and_a_readable_interrupted_run(tmp_path):
    proc = start(tmp_path, "--timeout", 200, dom=domain(50))
    text = read_until(proc, r"started /planner")
    children = pids(text)
    assert len(children) == 4, text
    end = time.monotonic() + 60
    while sim_time_in(tmp_path) < 2.0 and time.monotonic() < end:   # rows reach the disk as it runs
        time.sleep(0.5)
    time.sleep(2.5)                                                  # (the summary is rewritten every 2 s)
    proc.kill()                                                      # SIGKILL: no handler runs
    proc.wait(timeout=10)
    end = time.monotonic() + 10
    while any(alive(p) for p in children.values()) and time.monotonic() < end:
        time.sleep(0.1)
    assert not [n for n, p in children.items() if alive(p)]           # the kernel took the nodes with it
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["interrupted"] is True and summary["reason"].startswith("interrupted")
    assert summary["sim_time_s"] > 1.0
    rows = list(csv.DictReader(open(tmp_path / "trajectory.csv")))
    assert len(rows) > 10 and all(r["com_x"] for r in rows[:-1])


def wait_for_sim_time(out, t, timeout=90):
    end = time.monotonic() + timeout
    while sim_time_in(out) < t and time.monotonic() < end:
        time.sleep(0.2)
    return sim_time_in(out)


def test_restart_policy_restarts_a_crashed_local_nav_and_planner_and_the_run_goes_on(tmp_path):
    proc = start(tmp_path, "--restart-policy", "restart", "--sim-time", 40, "--timeout", 240, dom=domain(51))
    try:
        text = read_until(proc, r"started /planner")
        children = pids(text)
        wait_for_sim_time(tmp_path, 2.0)
        os.kill(children["local_nav"], signal.SIGKILL)
        text += read_until(proc, r"started /local_nav", 30)
        t_restart = sim_time_in(tmp_path)
        assert wait_for_sim_time(tmp_path, t_restart + 3.0) >= t_restart + 3.0     # it walks on after the restart
        os.kill(children["planner"], signal.SIGKILL)
        rest, _ = proc.communicate(timeout=240)
    finally:            # a failed check leaves no stack running in this domain for the next test
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)
            proc.wait(timeout=60)
    text += rest
    assert "/local_nav died (exit -9); restarting it in 1 s" in text and "/planner died (exit -9)" in text, text
    summary = json.loads((tmp_path / "summary.json").read_text())
    # The run went on to its end: its limit, or the goal (a few blocks away) when the walk is quick.
    assert summary["reason"] in ("sim time limit 40 s", "goal reached"), text
    assert summary["interrupted"] is False and summary["sim_time_s"] > t_restart + 3.0
    assert [d["node"] for d in summary["node_exits"]] == ["local_nav", "planner"]
    assert "restart 1 of /local_nav" in (tmp_path / "logs" / "local_nav.log").read_text()
    assert "restart 1 of /planner" in (tmp_path / "logs" / "planner.log").read_text()
    assert not [n for n, p in pids(text).items() if alive(p)]


def test_a_crashed_sim_ends_the_run_cleanly_even_with_restarts(tmp_path):
    proc = start(tmp_path, "--restart-policy", "restart", "--timeout", 200, dom=domain(52))
    text = read_until(proc, r"started /planner")
    children = pids(text)
    time.sleep(5)
    os.kill(children["cobra_sim"], signal.SIGKILL)
    rest, _ = proc.communicate(timeout=60)
    assert proc.returncode == 1 and "/cobra_sim died (exit -9)" in rest, rest
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["interrupted"] is False and summary["reason"] == "/cobra_sim died (exit -9)"
    assert not [n for n, p in children.items() if alive(p)]
