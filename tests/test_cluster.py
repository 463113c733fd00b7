"""scripts/train.py on a two-node Ray cluster on loopback (README "Training on a cluster").

tests/helpers/ray_two_nodes.py starts a head with no CPUs and a second node that offers the
custom resource ``cobra_rollout``, both on 127.0.0.1 and with token authentication on, and with
the workspace off their paths: a rollout worker can only run code that the job ships. The
tests assert that training runs its workers there, goes on when that node is killed and comes
back, and that a refused token, a missing token, an address with no cluster and a node that
lacks a dependency each end the run with exit 2 and a message that names the address.
"""

import json
import os
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import ROOT
from test_train import rows, tiny_config  # noqa: F401  (the fixture)

TOKEN = "cobra-two-node-test-token-5b1f0e6c2d7a4b8e9f00112233445566"
HELPER = Path(__file__).resolve().parent / "helpers" / "ray_two_nodes.py"


class TwoNodes:
    def __init__(self, tmp: Path):
        (tmp / "token").write_text(TOKEN)
        self.token = tmp / "token"
        env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "AMENT_PREFIX_PATH", "RAY_ADDRESS")}
        env.update(HOME=str(tmp), RAY_AUTH_MODE="token", RAY_AUTH_TOKEN_PATH=str(self.token))
        self.proc = subprocess.Popen([sys.executable, str(HELPER), "cobra_rollout"], cwd=tmp, env=env, text=True,
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=open(tmp / "cluster.err", "w"),
                                     start_new_session=True)
        up = self.event()
        self.address, self.node = up["address"], up["node"]

    def event(self) -> dict:
        line = self.proc.stdout.readline()
        assert line, f"the cluster helper ended (rc {self.proc.poll()}); see its cluster.err"
        return json.loads(line)

    def send(self, cmd: str) -> dict:
        self.proc.stdin.write(cmd + "\n")
        self.proc.stdin.flush()
        return self.event()

    def close(self) -> None:
        try:
            self.proc.communicate("quit\n", timeout=60)
        except subprocess.TimeoutExpired:
            os.killpg(self.proc.pid, 9)
            self.proc.wait()


@pytest.fixture(scope="module")
def two_nodes(tmp_path_factory):
    cluster = TwoNodes(tmp_path_factory.mktemp("cluster"))
    yield cluster
    cluster.close()


def train(cluster, *args, token_env=None, address=None, **kw):
    """train.py as a user on the driver's machine runs it: the token where Ray documents it
    (RAY_AUTH_TOKEN_PATH here), no RAY_AUTH_MODE (train.py turns it on)."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("RAY_AUTH")}
    env.update(token_env if token_env is not None else {"RAY_AUTH_TOKEN_PATH": str(cluster.token)})
    env["HOME"] = str(cluster.token.parent / "driver-home")        # no ~/.ray/auth_token of this machine's
    return subprocess.Popen([sys.executable, str(ROOT / "scripts" / "train.py"), "gaits", "--terrain", "T1",
                             "--no-progress", "--address", address or cluster.address, *map(str, args)], cwd=ROOT, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **kw)


def test_workers_run_on_the_second_node_with_shipped_code_and_training_outlives_losing_it(
        two_nodes, tmp_path, tiny_config):  # noqa: F811
    run = tmp_path / "run"
    proc = train(two_nodes, "--steps", 800, "--workers", 2, "--worker-resource", "cobra_rollout",
                 "--config", tiny_config, "--out", run)
    deadline = time.monotonic() + 300
    while not ((run / "progress.csv").is_file() and len(rows(run)) >= 2):
        assert proc.poll() is None, proc.communicate()[0][-3000:]
        assert time.monotonic() < deadline, "no progress within 300 s"
        time.sleep(1.0)
    killed = two_nodes.send("kill")                       # the machine with every worker is lost
    time.sleep(5.0)
    back = two_nodes.send("add")                          # and comes back (a new node, same resources)
    out, _ = proc.communicate(timeout=600)
    assert proc.returncode == 0, out[-3000:]
    steps = [int(r["env_steps"]) for r in rows(run)]
    assert steps == sorted(steps) and steps[-1] >= 800
    manifest = json.loads((run / "policy" / "manifest.json").read_text())
    assert manifest["workers"] == 2 and manifest["worker_restarts"] >= 1, manifest
    placed = json.loads((run / "workers.json").read_text())
    assert placed["address"] == two_nodes.address and placed["restarts"] >= 1
    nodes = {w["node_id"] for w in placed["workers"]}
    assert nodes == {back["node"]}, (nodes, killed, back)    # after the loss, on the node that came back
    assert all(w["resources"].get("cobra_rollout") == 2 and w["node_ip"] == "127.0.0.1" for w in placed["workers"])
    two_nodes.node = back["node"]


@pytest.mark.parametrize("case", ["wrong token", "no token", "no cluster"])
def test_a_cluster_that_refuses_or_is_absent_ends_the_run_with_exit_2_and_says_why(two_nodes, tmp_path, case):
    with socket.socket() as s:                           # a port on loopback where nothing listens
        s.bind(("127.0.0.1", 0))
        free = s.getsockname()[1]
    token_env = {"wrong token": {"RAY_AUTH_TOKEN": "not-the-cluster-token-" + "0" * 32}, "no token": {},
                 "no cluster": None}[case]
    address = f"127.0.0.1:{free}" if case == "no cluster" else two_nodes.address
    # Ray tries 20 times, a second apart, before it gives up on a refused token; 3 tries here
    proc = train(two_nodes, "--steps", 100, "--workers", 1, "--out", tmp_path / "run", address=address,
                 token_env=None if token_env is None else {**token_env, "RAY_gcs_server_port_wait_time_s": "3"})
    out, _ = proc.communicate(timeout=180)
    assert proc.returncode == 2, out[-3000:]
    last = out.strip().splitlines()[-1]
    assert last.startswith("train.py: error:") and address in last and "Traceback" not in out, out[-3000:]
    assert {"wrong token": "refused the token from the RAY_AUTH_TOKEN", "no token": "has none",
            "no cluster": "no Ray cluster answers"}[case] in last, last
    assert not (tmp_path / "run" / "checkpoints").exists()


def test_a_node_without_a_dependency_ends_the_run_with_exit_2_and_names_the_package(two_nodes, tmp_path, tiny_config):  # noqa: F811
    two_nodes.send("broken")
    proc = train(two_nodes, "--steps", 100, "--workers", 1, "--worker-resource", "broken",
                 "--config", tiny_config, "--out", tmp_path / "run")
    out, _ = proc.communicate(timeout=300)
    assert proc.returncode == 2, out[-3000:]
    last = out.strip().splitlines()[-1]
    assert "lacks the Python package 'mujoco'" in last and two_nodes.address in last and "requirements.txt" in last, last
    assert "Traceback" not in out, out[-3000:]


def test_bench_train_measures_the_cluster_beside_this_machine(two_nodes):
    env = {k: v for k, v in os.environ.items() if not k.startswith("RAY_AUTH")}
    env.update(RAY_AUTH_TOKEN_PATH=str(two_nodes.token), HOME=str(two_nodes.token.parent / "driver-home"))
    result = subprocess.run([sys.executable, str(ROOT / "scripts" / "bench.py"), "train", "--json", "--seconds", "2",
                             "--updates", "20", "--repeats", "2", "--address", two_nodes.address,
                             "--worker-resource", "cobra_rollout"], cwd=ROOT, env=env, capture_output=True,
                            text=True, timeout=600)
    assert result.returncode == 0, result.stderr[-3000:]
    out = json.loads(result.stdout)
    assert set(out["env_steps_per_s"]) == {"inproc", "ray_1", "ray_2"}
    assert all(v > 0 for v in out["env_steps_per_s"].values())
    assert {"scaling_efficiency_2", "learner_updates_per_s", "sb3_updates_per_s", "weight_sync_ms"} <= set(out)
    assert all(v > 0 for v in out["gemm_ms_per_update"].values()) and out["learner_over_sb3_ceiling"] > 0
    c = out["cluster"]
    assert c["address"] == two_nodes.address and c["workers"] == 2 and c["nodes"] == 1
    assert c["env_steps_per_s"] > 0 and c["weight_sync_ms"] > 0


def test_ray_node_refuses_a_node_on_loopback_and_bad_arguments_before_any_set_up():
    for args, says in ((["join", "127.0.0.1:6379"], "--host must be this machine's address"),
                       (["join", "10.0.0.5"], "expected HOST:PORT"), (["head", "--port", "0"], "--port must be"),
                       (["join", "10.0.0.5:6379", "--host", "10.0.0.6", "--resource", "a b"], "a Ray resource name")):
        out = subprocess.run([sys.executable, str(ROOT / "scripts" / "ray_node.py"), *args], cwd=ROOT,
                             capture_output=True, text=True, timeout=60)
        assert out.returncode == 2 and says in out.stderr and "Traceback" not in out.stderr, (args, out.stderr)
