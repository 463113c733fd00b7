"""The four node processes of a stack run: started, watched, restarted, stopped (runs in the venv).

Each node runs in a session (process group) of its own, so that a stop reaches everything it
started, and with a parent-death signal (Linux ``PR_SET_PDEATHSIG``: SIGKILL): if run_stack.py
itself is killed, even by SIGKILL, which no handler sees, the kernel kills the nodes with it
and none is left behind.

Restart policy (``--restart-policy``):
- ``fail`` (the default, as launch's ``respawn: false``): a node that dies ends the run;
- ``restart``: a /local_nav or /planner that dies is started again after a backoff (1 s, then
  doubled up to 30 s; at most ``max_restarts`` times per node), while the robot holds (in
  lockstep the sim waits for the tick's answer; in realtime /joint_ctrl holds the posture when
  its targets go stale). A /cobra_sim or /joint_ctrl that dies still ends the run: the sim's
  state and the controller's loop cannot be taken up again by a fresh process.
"""

from __future__ import annotations

import ctypes
import os
import signal
import subprocess
import time
from pathlib import Path

RESTARTABLE = ("local_nav", "planner")
BACKOFF_S = (1.0, 30.0)          # first delay, cap: the delay doubles with each restart
PR_SET_PDEATHSIG = 1


def _die_with_parent() -> None:
    """In the child, before exec: SIGKILL when the parent dies."""
    libc = ctypes.CDLL(None, use_errno=True)
    libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)


class NodeProcesses:
    def __init__(self, commands: dict[str, list[str]], log_dir: Path, policy: str = "fail", max_restarts: int = 5):
        if policy not in ("fail", "restart"):
            raise ValueError(f"restart policy: expected 'fail' or 'restart', got {policy!r}")
        self.commands, self.log_dir, self.policy, self.max_restarts = commands, Path(log_dir), policy, max_restarts
        self.children: dict[str, subprocess.Popen] = {}
        self.started_at: dict[str, float] = {}
        self.restarts: dict[str, int] = {name: 0 for name in commands}
        self.pending: dict[str, float] = {}           # name -> monotonic time of its restart
        self.deaths: list[dict] = []                  # every exit seen while running

    def start(self, name: str) -> None:
        log = open(self.log_dir / f"{name}.log", "a")
        if self.restarts[name]:
            log.write(f"\n---- run_stack: restart {self.restarts[name]} of /{name} ----\n")
            log.flush()
        self.children[name] = subprocess.Popen(self.commands[name], stdout=log, stderr=subprocess.STDOUT,
                                               start_new_session=True, env=os.environ.copy(),
                                               preexec_fn=_die_with_parent)
        log.close()
        self.started_at[name] = time.monotonic()
        print(f"started /{name} (pid {self.children[name].pid})", flush=True)

    def start_all(self) -> None:
        for name in self.commands:
            self.start(name)

    def poll(self) -> tuple[str, int] | None:
        """Handle exits and due restarts; (name, exit status) of a death that ends the run."""
        now = time.monotonic()
        for name, at in list(self.pending.items()):
            if now >= at:
                del self.pending[name]
                self.start(name)
        for name, proc in self.children.items():
            if name in self.pending or proc.poll() is None:
                continue
            self.deaths.append({"node": name, "exit": proc.returncode,
                                "after_s": round(now - self.started_at[name], 1)})
            if self.policy == "restart" and name in RESTARTABLE and self.restarts[name] < self.max_restarts:
                delay = min(BACKOFF_S[0] * 2 ** self.restarts[name], BACKOFF_S[1])
                self.restarts[name] += 1
                self.pending[name] = now + delay
                print(f"\n/{name} died (exit {proc.returncode}); restarting it in {delay:.0f} s "
                      f"(restart {self.restarts[name]} of at most {self.max_restarts}); the robot holds", flush=True)
                continue
            return name, proc.returncode
        return None

    def dead(self) -> tuple[str, int] | None:
        """A child that has exited and is not waiting for its restart."""
        for name, proc in self.children.items():
            if name not in self.pending and proc.poll() is not None:
                return name, proc.returncode
        return None

    def stop_all(self) -> None:
        """SIGINT, then SIGTERM, then SIGKILL, to each node's process group."""
        self.pending.clear()
        for sig, wait in ((signal.SIGINT, 5.0), (signal.SIGTERM, 3.0), (signal.SIGKILL, 2.0)):
            alive = [p for p in self.children.values() if p.poll() is None]
            if not alive:
                return
            for p in alive:
                try:
                    os.killpg(p.pid, sig)
                except ProcessLookupError:
                    pass
            deadline = time.monotonic() + wait
            while time.monotonic() < deadline and any(p.poll() is None for p in alive):
                time.sleep(0.05)

    def cpu_percent(self) -> dict:
        """CPU time of each child (user + system) over its wall time, in % of one core."""
        out = {}
        tick = os.sysconf("SC_CLK_TCK")
        for name, proc in self.children.items():
            try:
                fields = Path(f"/proc/{proc.pid}/stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            cpu_s = (int(fields[11]) + int(fields[12])) / tick          # utime + stime
            wall = time.monotonic() - self.started_at[name]
            out[name] = round(100.0 * cpu_s / max(wall, 1e-9), 1)
        return out
