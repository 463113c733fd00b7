"""Every script refuses bad arguments with exit status 2 and a message that names the argument."""

import subprocess
import sys

import pytest

from harness import ROOT

BAD = [
    ("run_stack.py", ["--rtf", "-1"], "--rtf"),
    ("run_stack.py", ["--cave-seed", "-3"], "--cave-seed"),
    ("run_stack.py", ["--goal", "a", "b"], "--goal"),
    ("run_stack.py", ["--sim-time", "0"], "--sim-time"),
    ("run_stack.py", ["--restart-policy", "sometimes"], "--restart-policy"),
    ("run_stack.py", ["--domain-id", "500"], "--domain-id"),
    ("train.py", ["gaits", "--terrain", "T1", "--steps", "0"], "--steps"),
    ("train.py", ["gaits", "--terrain", "T1", "--workers", "-1"], "--workers"),
    ("train.py", ["gaits", "--terrain", "T9"], "--terrain"),
    ("train.py", ["adaptors", "--arch", "dec", "--config",                  # a decSAC name on a central actor
                  str(ROOT / "ros_ws/src/cobra_local_nav/config/train_adaptors_central.yaml")], "--arch"),
    ("train.py", ["adaptors", "--arch", "state"], "--arch state"),              # an ablation: no shipped config
    ("evaluate.py", ["generalization", "--episodes", "0"], "--episodes"),
    ("evaluate.py", ["caves", "--cave-seeds", "-1"], "--cave-seeds"),
    ("evaluate.py", ["generalization", "--methods", "moonwalk"], "--methods"),
    ("evaluate.py", ["generalization", "--methods", "adaptive", "--policy", "adaptive=/nonexistent"], "--policy"),
    ("evaluate.py", ["speed", "--policy", "adaptive=results"], "--policy"),
    ("bench.py", ["sim", "--seconds", "-1"], "--seconds"),
    ("bench.py", ["planner", "--repeats", "0"], "--repeats"),
    ("bench.py", ["train", "--updates", "0"], "--updates"),
    ("bench.py", ["gaits", "--seed", "-1"], "--seed"),
    ("export_model.py", ["--out", "/tmp/never.xml", "--world", "cave", "--cave-seed", "-1"], "--cave-seed"),
    ("export_model.py", ["--out", "/tmp/never.xml", "--terrain", "T99"], "--terrain"),
    ("sim_demo.py", ["--seconds", "0"], "--seconds"),
    ("sim_demo.py", ["--terrain-seed", "-1"], "--terrain-seed"),
    ("compare_sb3.py", ["--steps", "0"], "--steps"),
    ("compare_sb3.py", ["--seeds", "-1"], "--seeds"),
    ("sweep_entropy.py", ["--fractions", "1.5"], "--fractions"),
]


@pytest.mark.parametrize("script, args, named", BAD, ids=[f"{s} {' '.join(a)}" for s, a, _ in BAD])
def test_a_bad_argument_is_refused_by_name(script, args, named):
    run = subprocess.run([sys.executable, str(ROOT / "scripts" / script), *args], capture_output=True, text=True,
                         timeout=300, cwd=ROOT)
    assert run.returncode == 2, (run.returncode, run.stdout[-2000:], run.stderr[-2000:])
    assert named in run.stderr and "Traceback" not in run.stderr, run.stderr[-2000:]
