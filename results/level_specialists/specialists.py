#!/usr/bin/env python3
"""Do the level terrains want sidewinders of their own? (issue 17's diagonal; README here)

    scan [GAIT] [OFFSET] [EPISODES] [WORKERS]
        A shipped residual gait (default residual_T6) with a fixed offset added to its base
        offset on one field at a time (cobra_local_nav.residual: the CPG input moves by OFFSET
        half ranges of that field), on T1, T2, T4 and T6, against the gait itself on the same
        episodes (paired). Training fields (terrain_train 2000-2039, reset seeds 40000+).
        Writes scan_<GAIT>_<OFFSET>.json and prints the table.
    heldout RESULT.json [...] [--terrains T..] [--episodes N] [--workers W] [--out FILE]
        Each search (train.py wave --over GAIT --terrain Ti) as the method GAIT+Ti (then --suffix): the gait with
        the search's mean x as its base offset, on the held-out episodes of the library's tables
        (fields 100000-100039, reset seeds 30000+; default 160 a cell, T1-T6), written as
        evaluate.py generalization --json writes them, so that results/library/summarize.py
        pairs them with results/library/lib160/.
Run: .venv/bin/python results/level_specialists/specialists.py scan | heldout ..."""

import argparse
import json
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
LEVEL = ("T1", "T2", "T4", "T6")
FIELDS = ("R_yaw", "R_pitch", "kappa", "psi", "omega", "delta", "yaw_offset")   # residual.RESIDUAL_DIM order


def cell(job):
    """(label, terrain, returns) of ``gait`` with base offset ``x`` (None: as shipped) or the
    shipped offset plus ``step`` on field k (x = (k, step))."""
    label, gait, terrain, x, seeds = job
    import numpy as np
    import torch
    torch.set_num_threads(1)
    from cobra_local_nav.learning.episodes import run_episodes
    from cobra_local_nav.learning.rollout import deterministic, shipped_worker
    worker, _ = shipped_worker(gait, terrain)
    wave = worker.env.get_wrapper_attr("residual")          # CobraCPGEnv's, over CobraTerrainEnv
    if isinstance(x, tuple):
        k, step = x
        moved = np.array(wave.offset, float)
        moved[k] = np.clip(moved[k] + step, -1.0, 1.0)
        wave.offset = moved
    elif x is not None:
        wave.offset = np.clip(np.asarray(x, float), -1.0, 1.0)
    eps = run_episodes(worker.env, deterministic(worker), seeds)
    return label, terrain, [e["return"] for e in eps]


def scan(argv):
    from cobra_bringup.evaluation.pool import run_jobs
    from cobra_local_nav.learning.episodes import episode_pairs, paired, summary
    gait = argv[0] if argv else "residual_T6"
    offset = float(argv[1]) if len(argv) > 1 else 0.1
    n = int(argv[2]) if len(argv) > 2 else 40
    workers = int(argv[3]) if len(argv) > 3 else 2
    seeds = episode_pairs(40000, n, (2000, 2039))
    jobs = [(("base", 0.0), gait, t, None, seeds) for t in LEVEL]
    jobs += [((FIELDS[k], s * offset), gait, t, (k, s * offset), seeds) for k in range(len(FIELDS)) for s in (1, -1)
             for t in LEVEL]
    outs = run_jobs(cell, jobs, workers, lambda o: f"{o[1]} {o[0][0]} {o[0][1]:+.2f}")
    base = {t: r for (f, _), t, r in outs if f == "base"}
    cells = [{"terrain": t, "field": None if f == "base" else f, "offset": off, "returns": r} for (f, off), t, r in outs]
    (HERE / f"scan_{gait}_{offset:g}.json").write_text(json.dumps(
        {"gait": gait, "offset": offset, "episodes": seeds, "cells": cells}, indent=1))
    print(f"{gait}, offset {offset:g} half ranges, {n} episodes a cell (fields 2000-2039, reset seeds 40000+)\n")
    print("| field | offset | " + " | ".join(LEVEL) + " |")
    print("|---|---|" + "---|" * len(LEVEL))
    print("| none | 0 | " + " | ".join(f"{summary(base[t])['mean']:.1f} ± {summary(base[t])['sem']:.1f}" for t in LEVEL) + " |")
    for f in FIELDS:
        for s in (1, -1):
            row = []
            for t in LEVEL:
                r = next(c["returns"] for c in cells if c["terrain"] == t and c["field"] == f and c["offset"] == s * offset)
                d = paired(r, base[t])
                row.append(f"{d['diff']:+.1f} ± {d['sem']:.1f}")
            print(f"| {f} | {s * offset:+g} | " + " | ".join(row) + " |")


def heldout(argv):
    from cobra_bringup.evaluation.pool import by_cell, episodes_json, run_jobs
    from cobra_local_nav.learning.episodes import episode_pairs, summary
    p = argparse.ArgumentParser(prog="specialists.py heldout")
    p.add_argument("results", nargs="+", type=Path, help="result.json of train.py wave --over searches")
    p.add_argument("--terrains", nargs="+", default=[f"T{i}" for i in range(1, 7)])
    p.add_argument("--episodes", type=int, default=160)
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--out", type=Path, default=HERE / "heldout160.json")
    p.add_argument("--suffix", default="", help="after each method's name GAIT+Ti (e.g. a second stage's /2)")
    args = p.parse_args(argv)
    fields = (100000, 100039)
    seeds = episode_pairs(30000, args.episodes, fields)
    jobs = []
    for path in args.results:
        result = json.loads(path.read_text())
        cfg = result["config"]
        if not cfg.get("over"):
            p.error(f"{path}: not a search under a trained gait (train.py wave --over)")
        label = f"{cfg['over']}+{cfg['terrain']}{args.suffix}"
        jobs += [(label, cfg["over"], t, result["x"], seeds) for t in args.terrains]
    outs = run_jobs(cell, jobs, args.workers, lambda o: f"{o[0]} on {o[1]}: {sum(o[2]) / len(o[2]):.1f}")
    results = by_cell(outs, summary)
    args.out.write_text(episodes_json("returns", results, seeds, fields))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    what, rest = (sys.argv[1], sys.argv[2:]) if len(sys.argv) > 1 else ("scan", [])
    {"scan": scan, "heldout": heldout}[what](rest)
