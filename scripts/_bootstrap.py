"""Set-up shared by every script: the .venv, the pinned requirements, the colcon build, the env.

``bootstrap()`` is called first thing by each script in scripts/. On a fresh clone it
1. creates ``.venv`` with the Python running the script (CPython 3.11),
2. installs ``requirements.txt`` into it (again whenever the file changes),
3. builds ``ros_ws`` with colcon (again whenever a file under ros_ws/src changes),
4. re-executes the script inside the venv with the workspace on the paths and the
   network rule applied (ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST, Ray on 127.0.0.1).
Each step prints what it is doing. Only the standard library is used here.
"""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
VENV = ROOT / ".venv"
VENV_PY = VENV / "bin" / "python"
WS = ROOT / "ros_ws"
REQUIREMENTS = ROOT / "requirements.txt"
PY_VERSION = f"python{sys.version_info.major}.{sys.version_info.minor}"

# The network rule (DEVELOPERS.md): nothing leaves loopback.
NETWORK_ENV = {
    "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST",
    "RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER": "0",
}


def say(msg: str) -> None:
    # Progress goes to stderr, so that a script's own stdout (e.g. --json) stays clean.
    print(f"[bootstrap] {msg}", file=sys.stderr, flush=True)


def _run(cmd: list[str], what: str, **kwargs) -> None:
    say(f"{what}: {' '.join(str(c) for c in cmd)}")
    start = time.monotonic()
    sys.stderr.flush()
    result = subprocess.run(cmd, stdout=sys.stderr, **kwargs)
    if result.returncode != 0:
        say(f"{what} failed (exit {result.returncode}); see the output above")
        sys.exit(result.returncode)
    say(f"{what}: done in {time.monotonic() - start:.0f} s")


def _digest(paths) -> str:
    h = hashlib.sha256()
    for p in sorted(paths):
        h.update(str(p.relative_to(ROOT)).encode())
        h.update(p.read_bytes())
    return h.hexdigest()


def ensure_venv() -> None:
    if sys.version_info[:2] != (3, 11):
        say(f"warning: this project is pinned for CPython 3.11, running {sys.version.split()[0]}")
    if not VENV_PY.exists():
        _run([sys.executable, "-m", "venv", str(VENV)], "creating .venv")
    stamp = VENV / ".requirements.sha256"
    want = _digest([REQUIREMENTS])
    if not stamp.exists() or stamp.read_text() != want:
        _run([str(VENV_PY), "-m", "pip", "install", "--progress-bar", "on", "-r", str(REQUIREMENTS)],
             "installing pinned requirements (first run: a few minutes)")
        stamp.write_text(want)


def workspace_sources() -> list[Path]:
    skip = {"__pycache__", ".pytest_cache", ".hypothesis"}
    return [p for p in (WS / "src").rglob("*")
            if p.is_file() and not skip.intersection(p.parts) and p.suffix != ".pyc"]


def install_sites() -> list[Path]:
    """Each built package's site-packages folder under ros_ws/install (what setup.bash puts on
    PYTHONPATH)."""
    install = WS / "install"
    prefixes = sorted(p for p in install.iterdir() if (p / "share" / p.name / "package.xml").exists()) \
        if install.exists() else []
    return [p / "lib" / PY_VERSION / "site-packages" for p in prefixes]


def link_workspace() -> None:
    """``.venv``'s cobra_ws.pth names the built packages' site-packages, so that the venv's
    Python imports them without a sourced setup.bash (a results/ script, `.venv/bin/python -c`);
    their share/ files are found from the install layout (cobra_common.share)."""
    pth = VENV / "lib" / PY_VERSION / "site-packages" / "cobra_ws.pth"
    text = "".join(f"{site}\n" for site in install_sites())
    if pth.parent.is_dir() and (not pth.exists() or pth.read_text() != text):
        pth.write_text(text)


def ensure_build() -> None:
    stamp = WS / "install" / ".sources.sha256"
    want = _digest(workspace_sources())
    if stamp.exists() and stamp.read_text() == want:
        link_workspace()
        return
    env = dict(os.environ, PATH=f"{VENV / 'bin'}{os.pathsep}{os.environ.get('PATH', '')}", **NETWORK_ENV)
    _run([str(VENV / "bin" / "colcon"), "build", "--event-handlers", "console_cohesion+",
          "--base-paths", "src"], "building ros_ws with colcon", cwd=WS, env=env)
    stamp.write_text(want)
    link_workspace()


def workspace_env(base: dict | None = None) -> dict:
    """The environment of a shell that sourced ros_ws/install/setup.bash, plus the network rule."""
    env = dict(os.environ if base is None else base)
    sites = [str(site) for site in install_sites()]
    prefixes = [site.parents[2] for site in install_sites()]

    def prepend(key, values):
        old = [v for v in env.get(key, "").split(os.pathsep) if v and v not in values]
        env[key] = os.pathsep.join(list(values) + old)

    prepend("PYTHONPATH", sites)
    prepend("AMENT_PREFIX_PATH", [str(p) for p in prefixes])
    prepend("PATH", [str(VENV / "bin")] + [str(p / "bin") for p in prefixes])
    env.update(NETWORK_ENV)
    env["VIRTUAL_ENV"] = str(VENV)
    return env


def bootstrap(build: bool = True) -> None:
    """Make sure the venv and workspace are ready, then run this script inside them. One
    process at a time sets up (a lock file): two scripts started together would otherwise
    both run pip or colcon on the same folders."""
    import fcntl
    with open(ROOT / ".bootstrap.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)          # released when the file closes
        ensure_venv()
        if build:
            ensure_build()
    if os.environ.get("COBRA_BOOTSTRAPPED") == "1" and Path(sys.prefix).resolve() == VENV.resolve():
        os.environ.update(NETWORK_ENV)
        return
    env = workspace_env()
    env["COBRA_BOOTSTRAPPED"] = "1"
    os.execve(str(VENV_PY), [str(VENV_PY), *sys.argv], env)
