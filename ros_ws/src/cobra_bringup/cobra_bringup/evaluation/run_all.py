"""evaluate.py all: every part of the evaluation, then REPORT.md (cobra_bringup.evaluation.report).

Full: every method on T1-T8 (``--episodes``, default 40: the paired rule's least), the mixing
ablation, five caves with RJ, CPG, DR, SAC, Ours, steered sidewinding and residual_T1, Ours through the ROS stack in cave 0,
the CoM and tactile figures, and the simulator speed. ``--quick``: the same steps, small
(a few methods and terrains, 1 episode, one cave for 20 s): a smoke test of the pipeline.
"""

from __future__ import annotations

import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path
from types import SimpleNamespace

import numpy as np

NON_TACTILE = ["scripted_sidewinding", "cpg", "dr", "rj", "residual_T1"]


def log(msg: str) -> None:
    print(f"[evaluate all] {msg}", file=sys.stderr, flush=True)


def tactile_patterns(seconds: float) -> dict:
    """Each scripted gait on flat ground (T1) and on the slope (T3): (ticks / 2, 207) forces."""
    from cobra_local_nav.gaits import gait_names
    from cobra_local_nav.open_loop import GaitRunner
    from cobra_sim.core import CobraSim
    from cobra_sim.worlds import make_terrain
    out = {}
    for ground, name in (("flat ground (T1)", "T1"), ("slope (T3)", "T3")):
        world = make_terrain(name, 0)
        for gait in gait_names():
            tac = GaitRunner(CobraSim(world), gait).run(2.0 + seconds).arrays()["tactile"]
            out[(gait, ground)] = tac[len(tac) - int(round(seconds / 0.02)):]
    return out


def _commit(root: Path, git_commit) -> str:
    """HEAD's commit, and the files (outside results/ and out/) changed from it."""
    changed = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=root, capture_output=True,
                             text=True).stdout.split("\n")
    changed = [line[3:] for line in changed if line.strip() and not line[3:].startswith(("results/", "out/"))]
    return git_commit(root) + (f" with uncommitted changes to {', '.join(changed[:5])}" if changed else "")


def run_all(args, methods_all: list[str], root: Path, command: str) -> int:
    from cobra_local_nav.policy_files import git_commit
    from cobra_local_nav.policy_registry import PolicyError, make_policy
    from cobra_sim.worlds import make_world, terrain_names
    from cobra_bringup.evaluation import figures, report
    from cobra_bringup.evaluation.caves import ros_check, run_job, write_run
    from cobra_bringup.evaluation.generalization import cell, mixing_cell
    from cobra_bringup.evaluation.pool import by_cell, finished, spawn_pool
    t_start = time.monotonic()
    commit = _commit(root, git_commit)          # the code the run starts from (its workers import it now)
    out = Path(args.report)
    (out / "figures").mkdir(parents=True, exist_ok=True)
    (out / "caves").mkdir(exist_ok=True)
    from cobra_bringup.evaluation.generalization import load_worker, shipped_wave
    unavailable = {}
    for m in methods_all:                        # what cannot load is a missing row, with its reason
        if not m.startswith("scripted_"):
            try:
                if shipped_wave(m) is None:      # a steered wave runs as its search ran it (generalization.cell)
                    load_worker(m, "T1")[0].env.close()
            except (ValueError, OSError) as exc:   # PolicyFileError: missing, corrupt, mismatched
                unavailable[m] = str(exc)
                log(f"{m} cannot be evaluated: {exc}")
    q = args.quick
    gen_methods = ["scripted_sidewinding", "M1", "cpg", "adaptive"] if q else list(methods_all)
    runnable = [m for m in methods_all if m not in unavailable]
    terrains = ["T1", "T7"] if q else terrain_names()
    episodes = 1 if q else args.episodes
    mix_methods = [m for m in ("adaptive", "sac", "adaptive_softmax") if m in runnable][:1 if q else 3]
    cave_seeds, time_limit = ([0], 20.0) if q else (args.cave_seeds, args.time_limit)
    cave_methods = []
    for m in (["scripted_sidewinding", "adaptive"] if q else args.cave_methods):      # evaluate.py's CAVES
        try:
            make_policy(m)
            cave_methods.append(m)
        except PolicyError as exc:               # shown as missing in the table, with the reason here
            log(f"caves: {m} cannot run ({exc})")
    from cobra_local_nav.learning.episodes import episode_pairs, summary
    from cobra_sim.worlds import seed_range
    terrain_seeds = tuple(args.terrain_seeds) if getattr(args, "terrain_seeds", None) else seed_range("terrain_eval")
    seeds = episode_pairs(args.seeds, episodes, terrain_seeds)      # held-out fields, paired
    gen_jobs = [(m, t, seeds) for m in gen_methods if m not in unavailable for t in terrains]
    mix_jobs = [(m, t, seeds) for m in mix_methods for t in terrains]
    cave_jobs = [(s, m, time_limit) for s in cave_seeds for m in cave_methods]
    est = ((len(gen_jobs) + len(mix_jobs)) * episodes * 0.8 + len(cave_jobs) * time_limit / 25) / args.workers / 60
    log(f"{len(gen_jobs)} generalization cells and {len(mix_jobs)} mixing cells x {episodes} episodes, "
        f"{len(cave_jobs)} cave runs (<= {time_limit:.0f} sim s each), then the ROS check, figures and the "
        f"simulator speed, on {args.workers} processes: about {est + (2 if q else 12):.0f} min")
    res = {"unavailable": unavailable}
    with spawn_pool(args.workers) as pool:
        returns = by_cell(finished(pool, cell, gen_jobs, lambda o: f"{o[0]} on {o[1]}: {np.mean(o[2]):.1f}",
                                   "[evaluate all] generalization "), summary)
        res["generalization"] = {"returns": returns, "methods": gen_methods, "terrains": terrains,
                                 "episodes": episodes, "seeds": [seeds[0][1], seeds[-1][1]],
                                 "terrain_seeds": list(terrain_seeds)}
        res["mixing"] = by_cell(finished(pool, mixing_cell, mix_jobs, lambda o: f"{o[0]} on {o[1]}",
                                         "[evaluate all] mixing "))
        runs, full = [], {}
        for run in finished(pool, run_job, cave_jobs, lambda r: f"{r['method']} in cave {r['cave_seed']}: "
                            f"{r['reason']} after {r['time_s']:.0f} s", "[evaluate all] caves "):
            write_run(out / "caves", run)
            full[(run["cave_seed"], run["method"])] = run
            runs.append({key: run[key] for key in ("cave_seed", "method", "success", "time_s", "path_m", "falls")})
    all_cave_methods = ["scripted_sidewinding", "adaptive"] if q else list(args.cave_methods)
    runs.sort(key=lambda r: (r["cave_seed"], all_cave_methods.index(r["method"])))
    res["caves"] = {"runs": runs, "methods": all_cave_methods, "cave_seeds": cave_seeds, "time_limit_s": time_limit}
    # The ROS check: Ours (else the stack's default) in the first cave, as long as the in-process run.
    ours = "adaptive" if (cave_seeds[0], "adaptive") in full else "scripted_sidewinding"
    ref = full.get((cave_seeds[0], ours))
    if ref is not None:
        sim_time = 3.0 if q else max(ref["time_s"], 1.0)
        log(f"ROS check: {ours} in cave {cave_seeds[0]} through run_stack.py for {sim_time:.0f} s of sim time")
        rc = ros_check(cave_seeds[0], ours, sim_time, out / "ros_check", root / "scripts" / "run_stack.py")
        res["ros_check"] = {k: v for k, v in rc.items() if k not in ("ros_xy", "inproc_xy", "times", "ros_output")}
    # Figures.
    figures.heatmap(returns, gen_methods, terrains, out / "figures" / "generalization.png")
    figures.cave_bars(runs, all_cave_methods, out / "figures" / "caves.png")
    world = make_world("cave", "T1", cave_seeds[0])
    base = [m for m in NON_TACTILE if (cave_seeds[0], m) in full]
    best = max(base, key=lambda m: (sum(r["success"] for r in runs if r["method"] == m),
                                    -np.mean([r["time_s"] for r in runs if r["method"] == m]))) if base else None
    shown = {f"{m}: {full[(cave_seeds[0], m)]['reason']} at {full[(cave_seeds[0], m)]['time_s']:.0f} s":
             np.asarray(full[(cave_seeds[0], m)]["trajectory"])[:, 1:3] for m in dict.fromkeys([ours, best]) if m}
    plan = ref["plan"] if ref else []
    figures.com_trajectories(world, shown, plan, out / "figures" / "com_trajectory.png")
    label = f"{ours} (Ours)" if ours == "adaptive" else f"{ours} (Ours could not run: the stack's default instead)"
    res["com_caption"] = (f"Cave {cave_seeds[0]}: the A* plan and the CoM of {label} and of {best}, the "
                          "best non-tactile method in the caves (most successes, then the shortest time).")
    res["selection_of"] = label
    sel = ref["selection"] if ref else []
    names = report.chooses_among("adaptive") if ours == "adaptive" else ["sidewinding"]
    if sel:
        figures.gait_selection(sel, names, out / "figures" / "gait_selection.png",
                               f"{ours}: gait per joint in cave {cave_seeds[0]}")
    log("tactile patterns")
    res["tactile_seconds"] = 1.0 if q else 6.0
    figures.tactile_patterns(tactile_patterns(res["tactile_seconds"]), out / "figures" / "tactile_patterns.png")
    log("learning curves")
    subprocess.run([sys.executable, str(root / "scripts" / "plot_learning.py"), "--out",
                    str(out / "figures" / "learning_curves.png")], check=True, capture_output=True)
    log("simulator speed (cobra_bringup.benchmarks.sim)")
    from cobra_bringup.benchmarks.sim import bench_sim
    res["speed"] = bench_sim(SimpleNamespace(seconds=0.5 if q else 10.0, repeats=1 if q else 5, terrain="T2",
                                             json=True))
    end = _commit(root, git_commit)
    if end != commit:                           # a long run: say that the tree moved under it
        commit += f" (the tree was at {end} when the run ended)"
    header = {"command": command, "commit": commit, "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
              "machine": f"{platform.machine()}, {os.cpu_count()} cores",
              "wall_min": (time.monotonic() - t_start) / 60}
    report.write(out, header, res)
    (out / "evaluation.json").write_text(json.dumps({"header": header, **{k: v for k, v in res.items()
                                                                           if k != "com_caption"}}, indent=1, default=str))
    log(f"wrote {out / 'REPORT.md'} in {header['wall_min']:.1f} min")
    return 0
