#!/usr/bin/env python3
"""Benchmarks, measured side by side in one run and printed as ratios.

    python3 scripts/bench.py sim            # simulator speed table (README "Simulator speed")
    python3 scripts/bench.py sim --json     # the same figures as JSON
    python3 scripts/bench.py gaits          # speed of each scripted gait (README "Gaits")
    python3 scripts/bench.py stack          # the ROS 2 stack (README "The ROS 2 stack")
    python3 scripts/bench.py planner        # A* across five caves (README "Planner")

``sim`` measures the real-time factor (simulated s per wall s, one core) of physics + PID +
tactile skin with 0, 50, 100, 150, 200 and 207 taxels on a curriculum terrain and on a full
cave, next to the same robot carrying 207 MuJoCo <touch> site sensors, and the Gymnasium
env's wall time per simulated second over that of bare mj_step on the same states.
The RTF configurations all drive the same scripted sidewinding gait; the CPG targets are
computed before timing, so only physics + PID + tactile are timed. The env overhead is taken
over the four scripted gaits, which load the contact solver differently (sidewinding lifts the
body, rolling keeps it down), and is also reported per gait. Configurations are interleaved
round-robin ``--repeats`` times and the median is reported.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _bootstrap import bootstrap  # noqa: E402

TAXEL_COUNTS = (0, 50, 100, 150, 200, 207)
PAPER_MUJOCO_RTF = {0: 110.3, 50: 31.79, 100: 24.37, 150: 19.92, 200: 12.37}  # paper Table 3


def gait_targets(n_ticks: int, dt: float, gait: str = "sidewinding"):
    import numpy as np
    from cobra_local_nav.cpg import CPG
    from cobra_local_nav.gaits import cpg_config, get_gait
    cfg = cpg_config()
    cpg = CPG(11, a=cfg["a"], mu=cfg["mu"], dt=dt)
    cpg.set_inputs(*get_gait(gait).cpg_inputs())
    cpg.reset()
    return np.array([cpg.step() for _ in range(n_ticks)])


class SimCase:
    """One timed configuration: a CobraSim with n taxels (or <touch> sensors) on a world."""

    def __init__(self, world, n_taxels: int, touch: bool, targets):
        from cobra_joint_ctrl.pid import JointPID, load_gains
        from cobra_sim.core import CobraSim
        from cobra_sim.params import load_robot_params
        params = load_robot_params()
        params = params.with_overrides(tactile={"n_taxels": 207 if touch else n_taxels})
        self.sim = CobraSim(world, params, touch_reference=touch)
        self.pid = JointPID(self.sim.n_joints, load_gains(self.sim.n_joints))
        self.read_tactile = n_taxels > 0 and not touch
        rates = params.simulation
        self.every = int(round(rates["control_rate"] / rates["tactile_rate"]))
        self.targets = targets

    def run(self) -> float:
        """Wall seconds for the whole target sequence, from the same start every time."""
        sim, pid = self.sim, self.pid
        sim.reset()
        pid.reset(sim.joint_positions())
        dt, every, read = sim.control_dt, self.every, self.read_tactile
        start = time.perf_counter()
        for k, target in enumerate(self.targets):
            sim.step(pid.update(target, sim.joint_positions(), sim.joint_velocities(), dt))
            if read and k % every == 0:
                sim.tactile()
        return time.perf_counter() - start


def env_overhead(terrain: str, targets) -> dict:
    """Env wall time per simulated second / bare mj_step time on the very same states."""
    import mujoco
    import numpy as np
    from cobra_sim.env import CobraTerrainEnv
    env = CobraTerrainEnv(terrain=terrain, episode_time=1e4)
    env.reset(seed=0)
    model, data = env.sim.model, env.sim.data
    spec = mujoco.mjtState.mjSTATE_INTEGRATION
    size = mujoco.mj_stateSize(model, spec)
    states = np.zeros((len(targets), size))
    start = time.perf_counter()
    for k, target in enumerate(targets):
        mujoco.mj_getState(model, data, states[k], spec)   # ~1 us; kept inside for the replay
        env.step(target)
    env_wall = time.perf_counter() - start
    bare = 0.0
    for k in range(len(targets)):
        mujoco.mj_setState(model, data, states[k], spec)
        t0 = time.perf_counter()
        mujoco.mj_step(model, data, nstep=env.sim.substeps)
        bare += time.perf_counter() - t0
    return {"env_wall": env_wall, "bare_wall": bare}


def paired_ratio(base_walls: list, other_walls: list) -> float:
    """RTF(other) / RTF(base), the median over repeats of runs made back to back."""
    return statistics.median(b / o for b, o in zip(base_walls, other_walls))


def bench_sim(args) -> dict:
    from cobra_sim.worlds import make_cave, make_terrain
    worlds = {"terrain": make_terrain(args.terrain, 0), "cave": make_cave(0)}
    dt = 0.01
    n_ticks = int(round(args.seconds / dt))
    targets = gait_targets(n_ticks, dt)
    cases = {}
    for name, world in worlds.items():
        counts = TAXEL_COUNTS if name == "terrain" else (0, 207)
        for n in counts:
            cases[(name, str(n))] = SimCase(world, n, False, targets)
        cases[(name, "touch")] = SimCase(world, 0, True, targets)
    from cobra_local_nav.gaits import gait_names
    gait_runs = {g: gait_targets(n_ticks, dt, g) for g in gait_names()}
    walls = {key: [] for key in cases}
    overhead = {g: [] for g in gait_runs}
    for case in cases.values():          # warm-up: loads the compiled kernels, fills caches
        case.run()
    for rep in range(args.repeats):
        for key, case in cases.items():
            walls[key].append(case.run())
        for gait, gait_run in gait_runs.items():
            overhead[gait].append(env_overhead(args.terrain, gait_run))
        if not args.json:
            print(f"  repeat {rep + 1}/{args.repeats} done", file=sys.stderr, flush=True)
    rtf = {k: args.seconds / statistics.median(v) for k, v in walls.items()}
    # Env overhead over the gait library: total env wall time over total bare mj_step time,
    # each gait driving the env for the same simulated time (per gait too, in the JSON).
    per_gait = {g: statistics.median(o["env_wall"] / o["bare_wall"] for o in runs)
                for g, runs in overhead.items()}
    env_ratio = statistics.median(
        sum(overhead[g][r]["env_wall"] for g in overhead) / sum(overhead[g][r]["bare_wall"] for g in overhead)
        for r in range(args.repeats))
    out = {
        "rtf": {w: {n: round(rtf[(w, n)], 2) for (ww, n) in cases if ww == w and n != "touch"}
                for w in worlds},
        "touch_reference_rtf": {w: round(rtf[(w, "touch")], 2) for w in worlds},
        "env_overhead": round(env_ratio, 3),
        "env_overhead_per_gait": {g: round(v, 3) for g, v in per_gait.items()},
        "ratio_207_to_0": {w: round(paired_ratio(walls[(w, "0")], walls[(w, "207")]), 3) for w in worlds},
        "touch_ratio_to_0": {w: round(paired_ratio(walls[(w, "0")], walls[(w, "touch")]), 3) for w in worlds},
        "paper_mujoco_rtf": PAPER_MUJOCO_RTF,
        "setup": {"terrain": args.terrain, "cave_seed": 0, "simulated_s": args.seconds,
                  "repeats": args.repeats, "gait": "sidewinding", "tactile_rate_hz": 50,
                  "env_gaits": list(gait_runs)},
    }
    return out


def bench_gaits(args) -> dict:
    """Speed of every scripted gait on flat ground and on each terrain (seeded, open loop)."""
    import numpy as np
    from cobra_local_nav.gaits import gait_names
    from cobra_local_nav.scripted import GaitRunner, speed
    from cobra_sim.core import CobraSim
    from cobra_sim.worlds import World, make_terrain, terrain_names
    flat = World(name="flat", description="flat plane", heights=np.zeros((161, 161)), cell=0.1,
                 origin=(-8.0, -8.0), friction=1.0, seed=0)
    worlds = {"flat": flat, **{t: make_terrain(t, args.seed) for t in terrain_names()}}
    table = {}
    for name, world in worlds.items():
        table[name] = {}
        for gait in gait_names():
            log = GaitRunner(CobraSim(world), gait).run(args.seconds, tactile=False)
            table[name][gait] = round(speed(log), 3)
        if not args.json:
            print(f"  {name} done", file=sys.stderr, flush=True)
    best = {w: max(row, key=row.get) for w, row in table.items()}
    return {"speed_m_s": table, "best": best, "body_length_m": 1.7,
            "setup": {"seconds": args.seconds, "terrain_seed": args.seed, "speed_after_s": 2.0}}


def print_gaits(out: dict) -> None:
    gaits = list(next(iter(out["speed_m_s"].values())))
    print("Scripted gait speed, m/s (body lengths/s), open loop from rest, after the first 2 s")
    print(f"{'world':<7}" + "".join(f"{g:>24}" for g in gaits) + "   best")
    for world, row in out["speed_m_s"].items():
        cells = "".join(f"{row[g]:>14.3f} ({row[g] / 1.7:.3f})" for g in gaits)
        print(f"{world:<7}{cells}   {out['best'][world]}")


def bench_stack(args) -> dict:
    """The whole stack: lockstep RTF with each executor, side by side, then realtime deadline
    misses and latency, and CPU per node, with the default executor."""
    import contextlib
    import os
    import tempfile
    from types import SimpleNamespace
    from stack_runner import StackRun
    from cobra_joint_ctrl.spin_ros import EXECUTORS
    runs = [("lockstep", kind) for kind in EXECUTORS] + [("realtime", EXECUTORS[0])]
    results = {}
    saved = os.environ.get("COBRA_EXECUTOR")
    try:
        for k, (mode, kind) in enumerate(runs):
            os.environ["ROS_DOMAIN_ID"] = str(1 + (os.getpid() + k) % 100)
            os.environ["COBRA_EXECUTOR"] = kind              # the children inherit it
            run_args = SimpleNamespace(cave_seed=0, goal="far", policy=None, mode=mode, rtf=1.0,
                                       timeout=args.seconds * 3 + 60, sim_time=args.seconds, quiet=True)
            with tempfile.TemporaryDirectory() as tmp, contextlib.redirect_stdout(sys.stderr):
                StackRun(run_args, Path(tmp)).run()
                results[mode, kind] = json.loads((Path(tmp) / "summary.json").read_text())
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
    r = out["realtime"]
    print(f"realtime at RTF 1: {100 * r['deadline_miss_ratio']:.2f} % of ticks missed their deadline "
          f"(target < 1 %); latency p50 {r['latency_ms_p50']:.2f} ms, p99 {r['latency_ms_p99']:.2f} ms; "
          f"achieved RTF {r['achieved_rtf']:.2f}")
    for label, key in (("lockstep", "cpu_percent"), ("realtime", "cpu_percent_realtime"),
                       ("lockstep, single executor", "cpu_percent_single_executor")):
        print(f"CPU per node (% of one core), {label}: " + ", ".join(f"{k} {v}" for k, v in out[key].items()))


def print_sim(out: dict) -> None:
    print("Real-time factor (simulated s / wall s, one core): physics + PID + tactile")
    header = "world     " + "".join(f"{n:>9}" for n in TAXEL_COUNTS) + "   <touch>x207"
    print(header)
    for w, row in out["rtf"].items():
        cells = "".join(f"{row.get(str(n), float('nan')):9.2f}" if str(n) in row else f"{'-':>9}"
                        for n in TAXEL_COUNTS)
        print(f"{w:<10}{cells}{out['touch_reference_rtf'][w]:14.2f}")
    paper = "".join(f"{PAPER_MUJOCO_RTF[n]:9.2f}" if n in PAPER_MUJOCO_RTF else f"{'-':>9}" for n in TAXEL_COUNTS)
    print(f"{'paper':<10}{paper}   (paper Table 3, MuJoCo)")
    for w in out["rtf"]:
        print(f"{w}: RTF(207 taxels) / RTF(0) = {out['ratio_207_to_0'][w]:.3f} (target >= 0.95); "
              f"<touch> reference / RTF(0) = {out['touch_ratio_to_0'][w]:.3f}")
    per_gait = ", ".join(f"{g} {v:.3f}" for g, v in out["env_overhead_per_gait"].items())
    print(f"env wall time per simulated s / bare mj_step time = {out['env_overhead']:.3f} over the "
          f"four scripted gaits (target <= 1.25); per gait: {per_gait}")


def corner_to_corner(world):
    """Free block centres nearest the cave's (0, 0) corner and its opposite corner."""
    import numpy as np
    rows, cols = np.nonzero(world.blocks == 0)
    centres = np.array([world.block_center(r, c) for r, c in zip(rows, cols)])
    sx, sy = world.size
    pick = lambda x, y: tuple(centres[np.argmin(np.hypot(centres[:, 0] - x, centres[:, 1] - y))])  # noqa: E731
    return pick(0.0, 0.0), pick(sx, sy)


def bench_planner(args) -> dict:
    """A* corner to corner on the block grid and on the 0.5 m costmap of caves 0-4, beside a
    plain heapq Dijkstra on the same costmap (medians of --repeats)."""
    from cobra_planner.costmap import Costmap, block_grid, inflate, traversal
    from cobra_planner.grid_astar import astar, dijkstra
    from cobra_planner.navigator import NavConfig
    from cobra_sim.worlds import make_cave
    cfg, caves = NavConfig(), []
    for seed in range(5):
        world = make_cave(seed)
        grid = world.traversability_grid()
        raw = Costmap.from_occupancy(grid["resolution"], grid["origin"], grid["width"], grid["height"], grid["data"])
        costmap = inflate(raw, cfg.robot_half_width, cfg.inflation_radius, cfg.cost_scaling)
        blocks = block_grid(costmap, cfg.block_size)
        start, goal = corner_to_corner(world)
        row = {"seed": seed, "start": [float(v) for v in start], "goal": [float(v) for v in goal],
               "cells": int(costmap.cost.size)}
        for name, g in (("block", blocks), ("costmap", costmap)):
            trav = traversal(g, cfg.cost_weight)
            astar(trav, g.cell_of(*start), g.cell_of(*goal))          # compiled before timing
            times = []
            for _ in range(args.repeats):
                t = time.perf_counter()
                result = astar(trav, g.cell_of(*start), g.cell_of(*goal))
                times.append(time.perf_counter() - t)
            row[f"{name}_ms"] = round(1e3 * statistics.median(times), 3)
            row[f"{name}_expanded"] = result.expanded
            row[f"{name}_path_m"] = round(float(sum(
                ((a - b) ** 2).sum() ** 0.5 for a, b in zip(result.cells[:-1], result.cells[1:]))) * g.resolution, 1)
        t = time.perf_counter()
        cost, expanded = dijkstra(trav, costmap.cell_of(*start), costmap.cell_of(*goal))
        row["dijkstra_ms"] = round(1e3 * (time.perf_counter() - t), 1)
        row["dijkstra_expanded"] = expanded
        row["expanded"] = row["costmap_expanded"]
        row["optimal"] = bool(abs(cost - result.cost) <= 1e-9 * cost)
        caves.append(row)
    return {"caves": caves, "block_ms_max": max(c["block_ms"] for c in caves),
            "costmap_ms_max": max(c["costmap_ms"] for c in caves)}


def print_planner(out: dict) -> None:
    print("A* corner to corner (median time), beside a plain heapq Dijkstra on the same 0.5 m costmap")
    print(f"{'cave':>4} {'block ms':>9} {'costmap ms':>11} {'expanded':>9} {'path m':>7} "
          f"{'Dijkstra ms':>12} {'Dij. expanded':>14} {'speed-up':>9}  same cost")
    for c in out["caves"]:
        print(f"{c['seed']:>4} {c['block_ms']:9.3f} {c['costmap_ms']:11.2f} {c['expanded']:9d} "
              f"{c['costmap_path_m']:7.1f} {c['dijkstra_ms']:12.1f} {c['dijkstra_expanded']:14d} "
              f"{c['dijkstra_ms'] / c['costmap_ms']:8.0f}x  {c['optimal']}")
    print(f"max: block grid {out['block_ms_max']:.3f} ms (target < 5), costmap {out['costmap_ms_max']:.2f} ms "
          "(target < 100; Nav2 Smac 2D: 243 ms for a 75 m path, its README)")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="what", required=True)
    sim = sub.add_parser("sim", help="simulator speed with and without the tactile skin")
    sim.add_argument("--json", action="store_true", help="print the figures as JSON")
    sim.add_argument("--seconds", type=float, default=10.0, help="simulated seconds per measurement")
    sim.add_argument("--repeats", type=int, default=5, help="interleaved repeats (median reported)")
    sim.add_argument("--terrain", default="T2", help="curriculum terrain preset")
    gaits = sub.add_parser("gaits", help="speed of each scripted gait on flat ground and T1-T8")
    gaits.add_argument("--json", action="store_true", help="print the figures as JSON")
    gaits.add_argument("--seconds", type=float, default=10.0, help="simulated seconds per run")
    gaits.add_argument("--seed", type=int, default=0, help="terrain seed")
    stack = sub.add_parser("stack", help="the ROS 2 stack: lockstep RTF, realtime deadlines, CPU per node")
    stack.add_argument("--json", action="store_true", help="print the figures as JSON")
    stack.add_argument("--seconds", type=float, default=20.0, help="simulated seconds per mode")
    planner = sub.add_parser("planner", help="A* across five caves, beside a heapq Dijkstra")
    planner.add_argument("--json", action="store_true", help="print the figures as JSON")
    planner.add_argument("--repeats", type=int, default=5, help="timed repeats (median reported)")
    args = parser.parse_args()
    if args.what == "gaits" and args.seconds <= 2.5:
        parser.error("--seconds must exceed 2.5 (speeds are taken after the first 2 s)")
    if getattr(args, "seconds", 1.0) <= 0 or getattr(args, "repeats", 1) < 1:
        parser.error("--seconds must be > 0 and --repeats >= 1")
    bootstrap()
    from cobra_sim.params import ParamError
    run, show = {"sim": (bench_sim, print_sim), "gaits": (bench_gaits, print_gaits),
                 "stack": (bench_stack, print_stack), "planner": (bench_planner, print_planner)}[args.what]
    try:
        out = run(args)
    except ParamError as exc:
        parser.error(str(exc))
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        show(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
