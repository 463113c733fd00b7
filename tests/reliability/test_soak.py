"""Soak: the whole stack for 30 minutes of sim time at full speed (lockstep). Memory must not
grow and the tick topics must keep their rate. Skipped by default (it takes 5-10 minutes of
wall time here); run it with

    COBRA_SOAK=1 .venv/bin/python -m pytest -s tests/reliability/test_soak.py

(inside the workspace's environment, as python3 scripts/test.py sets it up)."""

import csv
import os
import re
import subprocess
import sys
import time

import numpy as np
import pytest

from harness import ROOT, domain

SIM_MINUTES = float(os.environ.get("COBRA_SOAK_MINUTES", "30"))


def rss_mb(pid: int) -> float:
    """Resident set size; NaN for a process that is gone or exiting (a zombie has none)."""
    for line in open(f"/proc/{pid}/status"):
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return float("nan")


@pytest.mark.skipif(os.environ.get("COBRA_SOAK") != "1", reason="soak test: set COBRA_SOAK=1 to run it (5-10 min)")
def test_soak_memory_flat_and_rates_held(tmp_path):
    dom = domain(70)
    env = dict(os.environ, ROS_DOMAIN_ID=str(dom))
    seconds = SIM_MINUTES * 60
    proc = subprocess.Popen([sys.executable, str(ROOT / "scripts" / "run_stack.py"), "--out", str(tmp_path), "--quiet",
                             "--domain-id", str(dom), "--goal", "far", "--patrol", "--sim-time", str(seconds),
                             "--timeout", str(seconds * 2)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, env=env, cwd=ROOT)
    text = ""
    while "started /planner" not in text and proc.poll() is None:
        text += proc.stdout.readline()
    pids = {n: int(p) for n, p in re.findall(r"started /(\w+) \(pid (\d+)\)", text)}
    samples = []                                     # (sim s, {node: RSS MB}, wall s)
    start = time.monotonic()
    while proc.poll() is None:
        time.sleep(5)
        rows = list(csv.reader(open(tmp_path / "trajectory.csv")))
        sim = float(rows[-1][0]) if len(rows) > 1 else 0.0
        try:
            samples.append((sim, {n: rss_mb(p) for n, p in pids.items()}, time.monotonic() - start))
        except OSError:
            break                                    # the run is ending
    out, _ = proc.communicate(timeout=120)
    text += out
    assert f"sim time limit {seconds:.0f} s" in text, text[-3000:]
    samples = [s for s in samples if all(np.isfinite(list(s[1].values())))]   # (not a node that is exiting)
    sims = np.array([s[0] for s in samples])
    walls = np.array([s[2] for s in samples])
    late = sims > seconds * 0.2                      # after the warm-up (imports, JIT, first plan)
    print(f"\nsoak: {sims[-1]:.0f} s of sim time in {walls[-1]:.0f} s of wall time")
    for name in pids:
        rss = np.array([s[1][name] for s in samples])
        slope = np.polyfit(sims[late] / 60, rss[late], 1)[0]            # MB per sim minute
        print(f"  /{name:<10} RSS {rss[late][0]:7.1f} -> {rss[-1]:7.1f} MB, slope {slope:+.3f} MB/sim-min")
        assert slope < 0.5, (name, slope)            # < 15 MB over 30 sim minutes: no leak
    # Rates: the sim's tick rate in sim time is fixed by construction; what can fail is the
    # stack keeping up. The RTF of the last fifth must hold that of the second fifth.
    fifth = len(sims) // 5
    rtf_early = (sims[2 * fifth] - sims[fifth]) / (walls[2 * fifth] - walls[fifth])
    rtf_late = (sims[-1] - sims[-fifth]) / (walls[-1] - walls[-fifth])
    print(f"  real-time factor: {rtf_early:.2f} (second fifth) -> {rtf_late:.2f} (last fifth)")
    assert rtf_late > 0.7 * rtf_early
    import json
    stats = json.loads((tmp_path / "summary.json").read_text())["sim_stats"]
    print(f"  /cobra_sim: {stats['ticks']} ticks, latency p50 {stats['latency_ms_p50']:.2f} ms, "
          f"p99 {stats['latency_ms_p99']:.2f} ms, bad commands {stats['bad_commands']}")
    assert stats["ticks"] >= seconds * 100 * 0.999 and stats["bad_commands"] == 0
