"""cobra_local_nav.learning.cluster without a cluster: the token set-up, the staged workspace,
the ``ray start`` arguments and the errors that name the address (tests/test_cluster.py runs
the real two-node cluster)."""

import os
import socket
import subprocess
import sys
from pathlib import Path

import pytest

from cobra_local_nav.learning import cluster
from cobra_local_nav.learning.cluster import ClusterError, auth_env, auth_token, connect, node_env, ray_start_args


def test_the_token_mode_is_turned_on_only_where_a_token_is_found_and_no_mode_is_set(tmp_path):
    home = {"HOME": str(tmp_path)}
    assert auth_token(home) is None and "RAY_AUTH_MODE" not in auth_env(home)
    (tmp_path / ".ray").mkdir()
    (tmp_path / ".ray" / "auth_token").write_text("t" * 32)
    assert auth_token(home) == str(tmp_path / ".ray" / "auth_token") and auth_env(home)["RAY_AUTH_MODE"] == "token"
    assert auth_env({**home, "RAY_AUTH_MODE": "disabled"})["RAY_AUTH_MODE"] == "disabled"     # said: kept
    env = {"HOME": str(tmp_path / "nowhere"), "RAY_AUTH_TOKEN": "abc"}
    assert "RAY_AUTH_TOKEN environment variable" in auth_token(env) and auth_env(env)["RAY_AUTH_MODE"] == "token"
    missing = {"HOME": str(tmp_path), "RAY_AUTH_TOKEN_PATH": str(tmp_path / "absent")}
    assert auth_token(missing) is None        # Ray reads only the file the variable names


def test_a_node_runs_without_the_workspace_and_may_join_others():
    base = {"PYTHONPATH": "/ws", "AMENT_PREFIX_PATH": "/ws/install", "HOME": "/nonexistent",
            "RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER": "0", "PATH": "/usr/bin"}
    env = node_env(base, host="10.0.0.6")
    assert "PYTHONPATH" not in env and "AMENT_PREFIX_PATH" not in env and env["PATH"] == "/usr/bin"
    assert env["RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"] == "1"                 # takes other nodes
    assert node_env(base)["RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"] == "0"     # 127.0.0.1: loopback only
    assert env["RAY_worker_niceness"] == "0"                               # rollout workers are its work
    assert node_env({**base, "RAY_worker_niceness": "5"})["RAY_worker_niceness"] == "5"


def test_ray_start_arguments_of_a_head_and_of_a_node():
    head = ray_start_args(None, 6380, "10.0.0.5", cpus=0)
    assert head[:1] == ["start"] and "--head" in head and head[head.index("--port") + 1] == "6380"
    assert head[head.index("--node-ip-address") + 1] == "10.0.0.5" and head[head.index("--num-cpus") + 1] == "0"
    node = ray_start_args("10.0.0.5:6380", host="10.0.0.6", cpus=4, resources={"cobra_rollout": 4}, block=True)
    assert "--head" not in node and node[node.index("--address") + 1] == "10.0.0.5:6380"
    assert node[node.index("--resources") + 1] == '{"cobra_rollout": 4}' and node[-1] == "--block"


def test_the_staged_workspace_carries_its_share_files_and_is_what_a_bare_node_imports(tmp_path):
    dirs = cluster.stage_workspace(tmp_path)
    assert [Path(d).name for d in dirs] == list(cluster.WORKSPACE)
    assert (tmp_path / "cobra_sim" / "_share" / "config" / "worlds.yaml").is_file()
    assert (tmp_path / "cobra_local_nav" / "_share" / "policies" / "residual_T1" / "manifest.json").is_file()
    assert not list(tmp_path.rglob("__pycache__")) and not list(tmp_path.rglob("test_*.py"))
    env = {"PATH": os.environ.get("PATH", ""), "HOME": str(tmp_path), "PYTHONPATH": str(tmp_path)}
    code = ("from cobra_common.share import share_file; import cobra_local_nav.library as lib; "
            "print(share_file('cobra_sim', 'config', 'worlds.yaml')); print(lib.policies_dir())")
    out = subprocess.run([sys.executable, "-c", code], env=env, cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr[-2000:]
    lines = out.stdout.split()
    assert lines[0] == str(tmp_path / "cobra_sim" / "_share" / "config" / "worlds.yaml")
    assert lines[1] == str(tmp_path / "cobra_local_nav" / "_share" / "policies")


def test_an_address_without_a_cluster_is_refused_at_once_with_what_to_do():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    with pytest.raises(ClusterError, match=rf"no Ray cluster answers at 127.0.0.1:{port}.*ray_node.py head"):
        connect(f"127.0.0.1:{port}", 2)
    with pytest.raises(ClusterError, match="expected HOST:PORT"):
        connect("127.0.0.1:99999", 2)


def test_a_version_mismatch_names_the_address_and_the_fix(monkeypatch, tmp_path):
    import ray
    server = socket.socket()
    server.bind(("127.0.0.1", 0))
    server.listen()
    address = f"127.0.0.1:{server.getsockname()[1]}"

    def init(**kw):                  # what ray.init raises when the GCS has other versions
        assert kw["runtime_env"]["py_modules"] and kw["address"] == address
        try:
            raise RuntimeError("Version mismatch: The cluster was started with:\n    Ray: 2.59.0\n    Python: 3.11.7\n"
                               "This process on node 127.0.0.1 was started with:\n    Ray: 2.60.0\n    Python: 3.11.7")
        except RuntimeError as exc:
            raise ConnectionError(f"Failed to connect to Ray cluster at {address}") from exc

    monkeypatch.setattr(ray, "is_initialized", lambda: False)
    monkeypatch.setattr(ray, "init", init)
    with pytest.raises(ClusterError, match=rf"{address} runs another Ray or Python.*Ray: 2.59.0.*requirements.txt"):
        connect(address, 1, stage_dir=tmp_path)
    assert not list(tmp_path.iterdir())                    # the staged copy is gone
    server.close()


def test_a_worker_that_cannot_start_is_told_apart_from_a_missing_package():
    try:
        try:
            import no_such_package_here  # noqa: F401
        except ModuleNotFoundError as inner:
            raise RuntimeError("The actor died because of an error raised in its creation task") from inner
    except RuntimeError as exc:
        msg = str(cluster._start_failure(exc, "the Ray cluster at 10.0.0.5:6379"))
    assert "lacks the Python package 'no_such_package_here'" in msg and "10.0.0.5:6379" in msg
    other = str(cluster._start_failure(RuntimeError("disk full\n"), "the Ray cluster at 10.0.0.5:6379"))
    assert other.endswith("could not start on the Ray cluster at 10.0.0.5:6379: disk full")
