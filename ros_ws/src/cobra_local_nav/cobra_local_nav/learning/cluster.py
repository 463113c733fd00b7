"""Rollout workers on Ray (paper Fig. 7, across machines): the pool the trainer collects from.

``Workers(n=0)`` collects in this process. ``n > 0`` starts n Ray actors, either on a cluster
of this machine alone that the run starts by itself, bound to 127.0.0.1, or on a cluster that
already exists (``address``; README "Training on a cluster"). Joining one:

- **The job ships its own code.** The workspace's packages (``WORKSPACE``) are copied into a
  staging folder, each with its share/ files (config YAML, shipped policies) inside it as
  ``_share/``, where ``cobra_common.share.share_file`` looks first. They go to the cluster
  as the job's ``runtime_env`` ``py_modules``. A node therefore needs only the pinned
  requirements.txt (``scripts/ray_node.py`` prepares one and starts Ray on it).
- **Token authentication.** Ray sends its token only when ``RAY_AUTH_MODE=token``, and, for an
  explicit address, it does not switch that on by itself. When the mode is not set and a
  token is where Ray's documentation puts it (``RAY_AUTH_TOKEN``, the file
  ``RAY_AUTH_TOKEN_PATH`` names, or ``~/.ray/auth_token``), the mode is set to ``token``. A
  cluster without authentication accepts a token too.
- **Each failure is a ClusterError** that names the address and says what to do: nothing
  answers there, the token is refused or missing, Ray's or Python's versions differ, a node
  lacks a dependency, no node offers the workers' resource. train.py prints it and exits 2;
  a run's checkpoints are written atomically, so the last one stays whole.
- ``resource`` places each worker on a node that offers one unit of that custom resource
  (``ray start --resources '{"cobra_rollout": 4}'``). Each chunk reports the node its worker
  ran on (``placement()``).

A Ray worker that dies (its process, or its whole node) is restarted by Ray (max_restarts=-1),
which re-runs the collect it was on; the restarted worker reports weight version -1, and the
pool re-sends it the weights (its chunk is kept: off-policy data from an older actor is still
valid data).
"""

from __future__ import annotations

import contextlib
import importlib.util
import json
import os
import re
import shutil
import socket
import sys
import tempfile
from pathlib import Path

from cobra_common.share import SHIPPED as SHIPPED_SHARE, share_file   # a shipped package's share/ files
from cobra_local_nav.learning.rollout import RolloutWorker

WORKSPACE = ("cobra_common", "cobra_joint_ctrl", "cobra_sim", "cobra_local_nav", "cobra_planner")   # ros_ws/src's packages
SHARE_DIRS = ("config", "policies")
NUMBA_CACHE = "/tmp/cobra-numba-cache"   # per node: a restarted worker reuses the kernels compiled there
PREPARE = "python3 scripts/ray_node.py join HOST:PORT (README \"Training on a cluster\")"


class ClusterError(RuntimeError):
    """The cluster can't run the job; the message names the address and says what to do."""


def auth_token(env=None) -> str | None:
    """Where a process with environment ``env`` (default: this one's) finds a Ray token, in
    Ray's own order, or None."""
    env = os.environ if env is None else env
    if env.get("RAY_AUTH_TOKEN", "").strip():
        return "the RAY_AUTH_TOKEN environment variable"
    path = env.get("RAY_AUTH_TOKEN_PATH")
    if path:
        return f"the file {path} (RAY_AUTH_TOKEN_PATH)" if Path(path).expanduser().is_file() else None
    default = Path(env.get("HOME", Path.home())) / ".ray" / "auth_token"
    return str(default) if default.is_file() else None


def auth_env(env=None) -> dict:
    """``env`` (default: this process's) with RAY_AUTH_MODE=token where a token is found and
    no mode is set: what a driver or a ``ray start`` needs to send it."""
    env = dict(os.environ if env is None else env)
    if "RAY_AUTH_MODE" not in env and auth_token(env) is not None:
        env["RAY_AUTH_MODE"] = "token"
    return env


def _where(address: str | None) -> str:
    return f"the Ray cluster at {address}" if address else "the local Ray cluster"


def split_address(address: str) -> tuple[str, int]:
    m = re.fullmatch(r"([\w.\-]+):(\d{1,5})", address or "")
    if not m or not 0 < int(m.group(2)) < 65536:
        raise ClusterError(f"Ray cluster address {address!r}: expected HOST:PORT, for example 127.0.0.1:6379")
    return m.group(1), int(m.group(2))


def stage_workspace(dest: Path) -> list[str]:
    """Copy each workspace package (its Python package, and its share/ folders inside it as
    ``_share/``) into ``dest``; the folders, for ``runtime_env={"py_modules": ...}``."""
    skip = shutil.ignore_patterns("__pycache__", "*.pyc", "test", "tests", SHIPPED_SHARE)
    out = []
    for pkg in WORKSPACE:
        spec = importlib.util.find_spec(pkg)
        if spec is None or not spec.submodule_search_locations:
            raise ClusterError(f"the package {pkg} is not importable here: build the workspace "
                               "(python3 scripts/test.py or run_stack.py do it) before joining a cluster")
        target = dest / pkg
        shutil.copytree(Path(list(spec.submodule_search_locations)[0]), target, ignore=skip)
        for sub in SHARE_DIRS:                       # what the setup.py files install to share/
            try:
                src = share_file(pkg, sub)
            except FileNotFoundError:
                continue
            shutil.copytree(src, target / SHIPPED_SHARE / sub, ignore=skip)
        out.append(str(target))
    return out


def local_address_towards(host: str, port: int) -> str:
    """This machine's address on the route to host:port (127.0.0.1 for a head on loopback):
    where the cluster's workers reach this driver."""
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        try:
            s.connect((host, port))            # UDP: picks the route, sends nothing
            return s.getsockname()[0]
        except OSError:
            return "127.0.0.1"


def _why(exc: BaseException) -> str:
    """The innermost reason in an exception chain, as text."""
    parts = []
    while exc is not None and len(parts) < 8:
        parts.append(str(exc))
        exc = exc.__cause__ or exc.__context__
    return "\n".join(parts)


WORKER_NICENESS = "RAY_worker_niceness"     # Ray's own setting (its default: 15)


def connect(address: str | None, n: int, resource: str | None = None, stage_dir: Path | None = None) -> None:
    """ray.init for n workers: a local cluster on 127.0.0.1, or join ``address``, shipping the
    workspace; then check that the cluster offers n units of ``resource``. ClusterError (with
    what to do) for every way this can fail. A second call checks only."""
    if address:
        os.environ.update(auth_env())          # before Ray reads its config (it keeps the mode)
    import ray
    if not ray.is_initialized():
        _init(address, n, stage_dir)
    where = _where(address)
    if resource:
        offered = ray.cluster_resources().get(resource, 0.0)
        if offered < n:
            raise ClusterError(f"{n} rollout workers ask for one unit of the resource {resource!r} each, and "
                               f"{where} offers {offered:g}: start nodes with ray start --resources "
                               f"'{{\"{resource}\": K}}' (or python3 scripts/ray_node.py join HOST:PORT "
                               f"--resource {resource} --cpus K)")


@contextlib.contextmanager
def _ray_log_held():
    """Ray's C++ client writes a line to fd 2 for each failed try (20 of them, a second apart),
    and its error listener prints a worker's failed start, traceback and all, to stdout; the
    ClusterError says it once instead. What a successful step writes is shown after it."""
    held = []
    for fd, stream in ((1, sys.stdout), (2, sys.stderr)):
        stream.flush()
        tmp = tempfile.TemporaryFile()
        held.append((fd, stream, os.dup(fd), tmp))
        os.dup2(tmp.fileno(), fd)
    ok = False
    try:
        yield
        ok = True
    finally:
        for fd, stream, saved, tmp in held:
            stream.flush()
            os.dup2(saved, fd)
            os.close(saved)
            if ok:
                tmp.seek(0)
                stream.write(tmp.read().decode(errors="replace"))
                stream.flush()
            tmp.close()


def _init(address: str | None, n: int, stage_dir: Path | None) -> None:
    import ray
    if not address:
        # Ray starts its workers at nice 15, as background work. Here they are the simulator that
        # paces training, and beside busy processes at nice 0 they got a few percent of a core (a
        # 2-worker run beside two evaluation processes made 3 env steps/s, 16-20 at nice 0;
        # docs/training_on_a_cluster.md). Nodes of our own start them at 0 (node_env).
        os.environ.setdefault(WORKER_NICENESS, "0")
        # "local": a cluster of its own, even where another Ray runs (ray.init() would join it)
        ray.init(address="local", num_cpus=max(n, 1) + 1, include_dashboard=False, log_to_driver=False,
                 configure_logging=False, _node_ip_address="127.0.0.1")
        return
    host, port = split_address(address)
    try:
        socket.create_connection((host, port), timeout=5.0).close()
    except OSError as exc:
        raise ClusterError(f"no Ray cluster answers at {address} ({exc.strerror or exc}): start its head there "
                           f"(python3 scripts/ray_node.py head --port {port}, or ray start --head --port {port}), "
                           "or check the address and the firewall") from None
    staging = Path(tempfile.mkdtemp(prefix="cobra-job-", dir=stage_dir))
    try:
        modules = stage_workspace(staging)
        with _ray_log_held():
            ray.init(address=address, log_to_driver=False, configure_logging=False,
                     _node_ip_address=local_address_towards(host, port),
                     runtime_env={"py_modules": modules, "env_vars": {"NUMBA_CACHE_DIR": NUMBA_CACHE}})
    except ClusterError:
        raise
    except Exception as exc:  # noqa: BLE001  Ray raises ConnectionError/RuntimeError with the cause inside
        why = _why(exc)
        token = auth_token()
        if "InvalidAuthToken" in why or "AuthenticationError" in why or "Unauthenticated" in why:
            if token is None:
                raise ClusterError(
                    f"the Ray cluster at {address} asks for a token and this machine has none: copy the "
                    "head's ~/.ray/auth_token here (or export RAY_AUTH_TOKEN=<its contents>, or point "
                    "RAY_AUTH_TOKEN_PATH at a copy); `ray get-auth-token` on the head prints it") from None
            raise ClusterError(f"the Ray cluster at {address} refused the token from {token}: use the head's "
                               "token (~/.ray/auth_token on the head, `ray get-auth-token` prints it)") from None
        m = re.search(r"Version mismatch: (.*)", why, re.S)
        if m:
            raise ClusterError(f"the Ray cluster at {address} runs another Ray or Python than this process "
                               f"({' '.join(m.group(1).split())[:300]}): install the pinned requirements.txt on every "
                               f"node ({PREPARE})") from None
        raise ClusterError(f"could not join the Ray cluster at {address}: {why.splitlines()[0][:300]}") from None
    finally:
        shutil.rmtree(staging, ignore_errors=True)      # uploaded by ray.init (or not needed)


def ray_start_args(address: str | None = None, port: int = 6379, host: str = "127.0.0.1",
                   cpus: int | None = None, resources: dict | None = None, block: bool = False) -> list[str]:
    """The ``ray start`` arguments of a head (``address`` None: on host:port) or of a node that
    joins ``address``, listening on ``host``, with ``cpus`` and custom ``resources``."""
    args = ["start", "--node-ip-address", host, "--disable-usage-stats"]
    args += ["--head", "--port", str(port), "--include-dashboard", "false"] if address is None else ["--address", address]
    if cpus is not None:
        args += ["--num-cpus", str(int(cpus))]
    if resources:
        args += ["--resources", json.dumps(resources)]
    return args + (["--block"] if block else [])


def node_env(env=None, host: str = "127.0.0.1") -> dict:
    """The environment of a ``ray start`` on ``host``: the workspace off the paths (a node runs
    the code a job ships, not a local copy: on every machine the same), and the token mode on
    when a token is found. On loopback Ray stays on 127.0.0.1 and takes no other node (the
    network rule's RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER=0); on another address it takes nodes
    (=1, where Ray would also move a "127.0.0.1" to the machine's network address). Its workers
    run at nice 0 (_init says why) unless RAY_worker_niceness says otherwise."""
    env = auth_env(env)
    for key in ("PYTHONPATH", "AMENT_PREFIX_PATH", "COBRA_BOOTSTRAPPED"):
        env.pop(key, None)
    env["RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"] = "0" if is_loopback(host) else "1"
    env.setdefault(WORKER_NICENESS, "0")        # the rollout workers are the node's work (_init)
    return env


def is_loopback(host: str) -> bool:
    return host in ("localhost", "::1") or host.startswith("127.")


def ray_worker_class(resource: str | None = None):
    """RolloutWorker as a Ray actor that Ray restarts when its process dies, re-running the
    task it was on (a collect has no side effect but the env's state, so at-least-once is
    fine); on a node with one unit of ``resource`` when given."""
    import ray
    opts = {"num_cpus": 1, "max_restarts": -1, "max_task_retries": -1}
    if resource:
        opts["resources"] = {resource: 1}
    return ray.remote(**opts)(RolloutWorker)


def _start_failure(exc: BaseException, where: str) -> ClusterError:
    why = _why(exc)
    m = re.search(r"No module named '([^']+)'", why)
    if m:
        return ClusterError(f"a node of {where} lacks the Python package {m.group(1).split('.')[0]!r}, which a "
                            f"rollout worker imports: install the pinned requirements.txt there ({PREPARE})")
    line = next((ln for ln in reversed(why.splitlines()) if ln.strip()), repr(exc))
    return ClusterError(f"a rollout worker could not start on {where}: {line.strip()[:300]}")


class Workers:
    """N rollout workers behind one interface: in this process (n = 0) or Ray actors, on the
    local cluster or the one at ``address``, each on a node with ``resource`` when given."""

    def __init__(self, env_spec, actor_spec: dict, seed, n: int, address: str | None = None,
                 warmup_noise: float = 0.1, warmup_hold: int = 10, resource: str | None = None,
                 warmup_switch: dict | None = None):
        self.ray = None
        self.nodes: dict[int, str | None] = {}
        if n == 0:
            self.local = RolloutWorker(env_spec, actor_spec, seed, 0, warmup_noise, warmup_hold, warmup_switch)
            return
        connect(address, n, resource)
        import ray
        self.ray = ray
        self.where = _where(address)
        self.weights = None                      # (object ref, version) of the last push
        cls = ray_worker_class(resource)
        self.actors = [cls.remote(env_spec, actor_spec, seed, i, warmup_noise, warmup_hold, warmup_switch) for i in range(n)]
        self.pending = {}
        self.restarts = 0
        # worker index -> the incarnation last heard from; asked now, so that a worker killed
        # before its first chunk is still seen to come back as another
        print(f"starting {n} rollout workers on {self.where}", flush=True)
        with _ray_log_held():        # a worker that can't start: Ray's traceback, then ours, once
            try:
                first = ray.get([a.identity.remote() for a in self.actors])
            except (ray.exceptions.RayActorError, ray.exceptions.RuntimeEnvSetupError) as exc:
                self.close()
                ray.shutdown()           # and its error listener with it, before stderr is back
                raise _start_failure(exc, self.where) from None
        self.incarnations: dict[int, str] = {i: inc for i, (inc, _) in enumerate(first)}
        self.nodes = {i: node for i, (_, node) in enumerate(first)}

    def push(self, tensors, version) -> None:
        if self.ray is None:
            self.local.set_weights(tensors, version)
            return
        self.weights = (self.ray.put(tensors), version)
        for a in self.actors:                    # queued before each actor's next collect
            a.set_weights.remote(*self.weights)

    def next_chunk(self, n: int, warmup: str | None) -> dict:
        if self.ray is None:
            return self.local.collect(n, warmup)
        errors = (self.ray.exceptions.RayActorError, self.ray.exceptions.ActorUnavailableError)
        for i, a in enumerate(self.actors):
            if i not in self.pending.values():
                self.pending[a.collect.remote(n, warmup)] = i
        while True:
            ready, _ = self.ray.wait(list(self.pending), num_returns=1)
            i = self.pending.pop(ready[0])
            try:
                out = self.ray.get(ready[0])
            except errors:                       # died for good, or still restarting: ask again
                self.pending[self.actors[i].collect.remote(n, warmup)] = i
                continue
            self._count_restart(i, out)
            if out["version"] < 0 and self.weights is not None:
                # A restarted worker (Ray re-ran its constructor) lost the weights.
                self.actors[i].set_weights.remote(*self.weights)
            self.pending[self.actors[i].collect.remote(n, warmup)] = i
            return out

    def _count_restart(self, i: int, out: dict) -> None:
        """A new incarnation of worker i is a restart. Its weights version cannot tell: Ray may
        replay a set_weights queued during the restart before the retried collect."""
        seen = self.incarnations.get(i)
        if seen is not None and seen != out["incarnation"]:
            self.restarts += 1
        self.incarnations[i] = out["incarnation"]
        self.nodes[i] = out.get("node")

    def placement(self) -> list[dict]:
        """Each worker's node, as last heard from: its id, address and resources (Ray only)."""
        if self.ray is None:
            return []
        try:
            info = {nd["NodeID"]: nd for nd in self.ray.nodes()}
        except Exception:   # noqa: BLE001  the cluster is gone: the ids are still worth keeping
            info = {}
        return [{"worker": i, "node_id": node, "node_ip": info.get(node, {}).get("NodeManagerAddress"),
                 "resources": info.get(node, {}).get("Resources", {})} for i, node in sorted(self.nodes.items())]

    def selection_returns(self, seeds) -> list[float]:
        if self.ray is None:
            return self.local.selection_returns(seeds)
        return self.ray.get(self.actors[0].selection_returns.remote(seeds))

    def close(self) -> None:
        if self.ray is not None:
            try:                                 # let the chunks in flight finish (< 1 s):
                outs = self.ray.get(list(self.pending), timeout=90)   # a killed task is retried (a
                # restarted worker process takes 10-40 s to import and build its env on a loaded machine)
                # A worker restarted near the end answers only now: count it as next_chunk does.
                for i, out in zip(self.pending.values(), outs):
                    self._count_restart(i, out)
            except Exception:   # noqa: BLE001  a dead or restarting worker: kill it anyway
                pass
            self.pending = {}
            for a in self.actors:
                self.ray.kill(a, no_restart=True)
