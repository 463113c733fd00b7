"""The ROS 2 stack: lockstep RTF per executor, realtime deadlines and latency, CPU per node."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

def _free_port() -> int:
    import socket
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def bench_stack(args) -> dict:
    """The whole stack: lockstep RTF with each executor, side by side, then realtime deadline
    misses and latency, and CPU per node, with the default executor."""
    import contextlib
    import os
    import tempfile
    from types import SimpleNamespace
    from cobra_bringup.stack_runner import StackRun
    from cobra_common.spin_ros import EXECUTORS
    # the live view's run right after the plain one it is compared with
    runs = [("lockstep", EXECUTORS[0]), ("foxglove", EXECUTORS[0])] + [("lockstep", kind) for kind in EXECUTORS[1:]] \
        + [("realtime", EXECUTORS[0])]
    results = {}
    saved = os.environ.get("COBRA_EXECUTOR")
    try:
        for k, (mode, kind) in enumerate(runs):
            os.environ["ROS_DOMAIN_ID"] = str(1 + (os.getpid() + k) % 100)
            os.environ["COBRA_EXECUTOR"] = kind              # the children inherit it
            port = _free_port() if mode == "foxglove" else None     # lockstep with the live view watched
            run_args = SimpleNamespace(cave_seed=0, goal="far", policy=None, mode=mode.replace("foxglove", "lockstep"),
                                       rtf=1.0, timeout=args.seconds * 3 + 60, sim_time=args.seconds, quiet=True,
                                       foxglove=port)
            with tempfile.TemporaryDirectory() as tmp, contextlib.redirect_stdout(sys.stderr):
                run = StackRun(run_args, Path(tmp))
                # a viewer in a process of its own, subscribed to what the layout shows
                # (cobra_viz.ws_client), until the run ends and its server with it
                viewer = None if port is None else subprocess.Popen(
                    [sys.executable, "-m", "cobra_viz.ws_client", f"ws://127.0.0.1:{port}"],
                    stdout=subprocess.PIPE, text=True)
                run.run()
                results[mode, kind] = json.loads((Path(tmp) / "summary.json").read_text())
                if viewer is not None:
                    out, _ = viewer.communicate(timeout=60)
                    results[mode, kind]["client_frames"] = int(out.strip() or 0)
    finally:
        os.environ.pop("COBRA_EXECUTOR", None) if saved is None else os.environ.update(COBRA_EXECUTOR=saved)
    default = EXECUTORS[0]
    lock, real = results["lockstep", default], results["realtime", default]
    stats = real["sim_stats"] or {}
    by_kind = {kind: results["lockstep", kind]["mean_rtf"] for kind in EXECUTORS}
    return {"lockstep_rtf": lock["mean_rtf"],
            "lockstep_rtf_by_executor": by_kind,
            "executor_ratio": round(by_kind["events"] / max(by_kind["single"], 1e-9), 3),
            "lockstep_latency_ms": {k: round(v, 3) for k, v in (lock["sim_stats"] or {}).items()
                                    if k.startswith("latency")},
            "realtime": {"deadline_miss_ratio": round(stats.get("deadline_miss_ratio", float("nan")), 4),
                         "latency_ms_p50": round(stats.get("latency_ms_p50", float("nan")), 3),
                         "latency_ms_p99": round(stats.get("latency_ms_p99", float("nan")), 3),
                         "achieved_rtf": real["mean_rtf"]},
            "foxglove": {"lockstep_rtf": results["foxglove", default]["mean_rtf"],
                         "ratio": round(results["foxglove", default]["mean_rtf"] / max(lock["mean_rtf"], 1e-9), 3),
                         "client_messages": results["foxglove", default]["client_frames"]},
            "cpu_percent": lock["cpu_percent"], "cpu_percent_realtime": real["cpu_percent"],
            "cpu_percent_single_executor": results["lockstep", "single"]["cpu_percent"],
            "setup": {"cave_seed": 0, "goal": "far", "simulated_s": args.seconds, "executor": default}}


def print_stack(out: dict) -> None:
    by = out["lockstep_rtf_by_executor"]
    print(f"lockstep: RTF {out['lockstep_rtf']:.2f} (target >= 5) with the {out['setup']['executor']} executor; "
          f"sim-to-effort latency p50 {out['lockstep_latency_ms'].get('latency_ms_p50', float('nan')):.2f} ms, "
          f"p99 {out['lockstep_latency_ms'].get('latency_ms_p99', float('nan')):.2f} ms")
    print("lockstep RTF by executor: " + ", ".join(f"{k} {v:.2f}" for k, v in by.items())
          + f"; events / single = {out['executor_ratio']:.2f}")
    f = out["foxglove"]
    print(f"lockstep with the Foxglove live view and a viewer subscribed to the layout's topics: RTF "
          f"{f['lockstep_rtf']:.2f}, {f['ratio']:.2f} of the plain run (target >= 0.90); the viewer got "
          f"{f['client_messages']} messages")
    r = out["realtime"]
    print(f"realtime at RTF 1: {100 * r['deadline_miss_ratio']:.2f} % of ticks missed their deadline "
          f"(target < 1 %); latency p50 {r['latency_ms_p50']:.2f} ms, p99 {r['latency_ms_p99']:.2f} ms; "
          f"achieved RTF {r['achieved_rtf']:.2f}")
    for label, key in (("lockstep", "cpu_percent"), ("realtime", "cpu_percent_realtime"),
                       ("lockstep, single executor", "cpu_percent_single_executor")):
        print(f"CPU per node (% of one core), {label}: " + ", ".join(f"{k} {v}" for k, v in out[key].items()))
