#!/usr/bin/env python3
"""Evaluate the shipped policies (paper Table 1): returns of each method on each terrain.

    python3 scripts/evaluate.py generalization                          # every method, T1..T8
    python3 scripts/evaluate.py generalization --methods M1 M2 --terrains T1 T2 --episodes 5
    python3 scripts/evaluate.py generalization --json > table.json
    python3 scripts/evaluate.py generalization --methods adaptive M1 M5 --terrains P1 P2   # phase 2's terrains
    python3 scripts/evaluate.py mixing      # one-hot Adaptors against the softmax mixture (the ablation)

A method is a /local_nav policy name (scripted_<gait>, adaptive, sac, cpg, dr, tac, rj) or a
library gait M1..M6. Each runs in the env it was trained in (its manifest's; CobraCPG-v0 for
the scripted gaits) with the evaluation terrain swapped in, on episodes with fixed reset
seeds (--seeds, default 30000..: neither the trainers' selection seeds 10000.. nor the
held-out test seeds 20000.. of the manifests). Cells run in parallel processes (--workers).
--json prints {"returns": {METHOD: {TERRAIN: {"mean": x, "std": x, "n": n}}}}; otherwise a
markdown table. ``mixing`` measures how far the Adaptors' gait weights are from one gait per
joint (one-hot: entropy 0) toward the average gait (entropy log m), the paper's softmax
ablation ({"mixing": {METHOD: {TERRAIN: {"entropy_over_log_m", "max_weight", "return", "n"}}}}). Returns are on the 0.5 s policy step (RJ's 0.1 s steps: r1 weighted by 0.2). (The evaluation issue extends this script with caves, speed and tactile.)
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _bootstrap import bootstrap  # noqa: E402

LIBRARY = [f"M{i}" for i in range(1, 7)]
LEARNED = LIBRARY + ["cpg", "dr", "rj", "tac", "sac", "adaptive", "adaptive_softmax"]
SCRIPTED = ["scripted_sidewinding", "scripted_lateral_rolling", "scripted_helical_rolling", "scripted_tumbling"]
MIXING = ["adaptive", "sac", "adaptive_softmax"]
EPISODE = {"episode_time": 30.0}


def load_worker(method: str, terrain: str):
    """A rollout worker with the shipped policy ``method`` in its training env on ``terrain``."""
    from cobra_local_nav.learning.policy_io import load_policy
    from cobra_local_nav.learning.rollout import RolloutWorker
    from cobra_local_nav.library import policies_dir
    tensors, manifest = load_policy(policies_dir() / method)
    if manifest["kind"] == "adaptors":             # refused over another library
        from cobra_local_nav.library import adaptor_library
        adaptor_library(manifest)
    kwargs = {k: v for k, v in manifest["env"]["kwargs"].items() if k not in ("terrain", "randomize")}
    spec = {"id": manifest["env"]["id"], "kwargs": {**kwargs, "terrain": terrain, "terrain_seed": 0, **EPISODE}}
    worker = RolloutWorker(spec, manifest.get("actor", {"kind": "gaussian", "hidden": manifest["hidden"]}), seed=0)
    worker.set_weights(tensors, 0)
    return worker, kwargs


def deterministic(worker):
    """The worker's actor as a run_episodes policy: its most likely action, in env units."""
    from cobra_local_nav.learning.rollout import flatten_obs
    space = worker.env.observation_space
    return lambda env, obs: worker.env_action(worker.policy_action(flatten_obs(space, obs), deterministic=True))


def cell(job: tuple) -> tuple:
    """(method, terrain, returns) of one method on one terrain."""
    method, terrain, seeds = job
    import torch
    torch.set_num_threads(1)
    from cobra_local_nav.learning.evaluate import run_episodes, scripted
    from cobra_local_nav.learning.rollout import make_env
    if method.startswith("scripted_"):
        env = make_env({"id": "CobraCPG-v0", "kwargs": {"tactile": False, "terrain": terrain, **EPISODE}})
        eps = run_episodes(env, scripted(method.removeprefix("scripted_")), seeds)
        return method, terrain, [e["return"] for e in eps]
    worker, kwargs = load_worker(method, terrain)
    eps = run_episodes(worker.env, deterministic(worker), seeds)
    # r1 is paid every step: an env with shorter steps (RJ: 0.1 s) sums it more often. Its
    # return is put on the 0.5 s step of the others: r1 x (step / 0.5 s) + r2.
    scale = float(kwargs.get("policy_dt", 0.5)) / 0.5
    return method, terrain, [e["r1"] * scale + e["r2"] for e in eps]


def mixing_cell(job: tuple) -> tuple:
    """(method, terrain, stats) of the Adaptors' gait weights: per step and joint, the
    entropy of the weights over the m gaits (in units of log m: 0 is one gait, 1 the average
    gait) and the largest weight, with the return."""
    method, terrain, seeds = job
    import numpy as np
    import torch
    torch.set_num_threads(1)
    from cobra_local_nav.learning.evaluate import run_episodes
    worker, _ = load_worker(method, terrain)
    act, weights_of = deterministic(worker), worker.env.get_wrapper_attr("weights")
    weights = []

    def recorded(env, obs):
        a = act(env, obs)
        weights.append(weights_of(a))                           # (m, n) for this step
        return a
    eps = run_episodes(worker.env, recorded, seeds)
    w = np.stack(weights)                                       # (steps, m, n)
    entropy = -(w * np.log(np.clip(w, 1e-12, 1.0))).sum(1) / np.log(w.shape[1])
    return method, terrain, {"entropy_over_log_m": float(entropy.mean()), "max_weight": float(w.max(1).mean()),
                             "return": float(np.mean([e["return"] for e in eps])), "n": len(seeds)}


def table(results: dict, methods, terrains) -> str:
    lines = ["| method | " + " | ".join(terrains) + " |", "|---" * (len(terrains) + 1) + "|"]
    for m in methods:
        row = []
        for t in terrains:
            c = results.get(m, {}).get(t)
            row.append("missing" if c is None else f"{c['mean']:.1f} ± {c['std']:.1f}")
        lines.append(f"| {m} | " + " | ".join(row) + " |")
    return "\n".join(lines)


def mixing_table(results: dict, methods, terrains) -> str:
    """Per method: the weights' entropy (log m units) and largest weight, over the terrains."""
    lines = ["| method | weight entropy / log m | largest weight | return |", "|---|---|---|---|"]
    for m in methods:
        cells = [results[m][t] for t in terrains if t in results.get(m, {})]
        if not cells:
            lines.append(f"| {m} | missing | missing | missing |")
            continue
        mean = {k: sum(c[k] for c in cells) / len(cells) for k in ("entropy_over_log_m", "max_weight", "return")}
        lines.append(f"| {m} | {mean['entropy_over_log_m']:.3f} | {mean['max_weight']:.3f} | {mean['return']:.1f} |")
    return "\n".join(lines)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("what", choices=["generalization", "mixing"])
    p.add_argument("--methods", nargs="+", help="default: every method (generalization); "
                   f"{' '.join(MIXING)} (mixing)")
    p.add_argument("--terrains", nargs="+", help="default: T1..T8 (worlds.yaml terrains); the phase-2 "
                   "terrains P1.. on request")
    p.add_argument("--episodes", type=int, default=10)
    p.add_argument("--seeds", type=int, default=30_000, help="first reset seed (episodes use seed, seed+1, ...)")
    p.add_argument("--workers", type=int, default=2, help="parallel processes")
    p.add_argument("--json", action="store_true")
    args = p.parse_args(argv)
    if args.methods is None:
        args.methods = SCRIPTED + LEARNED if args.what == "generalization" else list(MIXING)
    if args.what == "mixing" and not set(args.methods) <= set(MIXING):
        p.error(f"mixing: --methods must be among {MIXING} (the Adaptors)")
    bad = [m for m in args.methods if m not in SCRIPTED + LEARNED]
    if bad:
        p.error(f"--methods: unknown {bad}; choose from {SCRIPTED + LEARNED}")
    if not 1 <= args.episodes <= 1000 or not 1 <= args.workers <= 64 or args.seeds < 0:
        p.error("--episodes in 1..1000, --workers in 1..64, --seeds >= 0")
    bootstrap()
    import multiprocessing as mp
    import numpy as np
    from cobra_sim.worlds import adaptation_terrain_names, terrain_names
    known = terrain_names() + adaptation_terrain_names()
    args.terrains = args.terrains or terrain_names()
    bad = [t for t in args.terrains if t not in known]
    if bad:
        p.error(f"--terrains: unknown {bad}; choose from {known}")
    from cobra_local_nav.library import policies_dir
    missing = [m for m in args.methods if m in LEARNED and not (policies_dir() / m / "manifest.json").is_file()]
    methods = [m for m in args.methods if m not in missing]
    if missing:
        print(f"not shipped (shown as missing): {missing}", file=sys.stderr)
    seeds = list(range(args.seeds, args.seeds + args.episodes))
    jobs = [(m, t, seeds) for m in methods for t in args.terrains]
    print(f"{len(jobs)} cells x {args.episodes} episodes on {args.workers} processes "
          f"(about {len(jobs) * args.episodes * 0.6 / args.workers / 60:.0f} min at ~0.6 s an episode)", file=sys.stderr)
    results, t0 = {}, time.monotonic()
    with mp.get_context("spawn").Pool(args.workers) as pool:
        for k, (m, t, out) in enumerate(pool.imap_unordered(cell if args.what == "generalization" else mixing_cell,
                                                             jobs), 1):
            if args.what == "mixing":
                results.setdefault(m, {})[t] = out
                print(f"[{k}/{len(jobs)}] {m} on {t}: weight entropy {out['entropy_over_log_m']:.2f} log m "
                      f"({time.monotonic() - t0:.0f} s)", file=sys.stderr, flush=True)
                continue
            results.setdefault(m, {})[t] = {"mean": float(np.mean(out)), "std": float(np.std(out)), "n": len(out)}
            print(f"[{k}/{len(jobs)}] {m} on {t}: {np.mean(out):.1f} ({time.monotonic() - t0:.0f} s)",
                  file=sys.stderr, flush=True)
    if args.what == "mixing":
        if args.json:
            print(json.dumps({"mixing": results, "seeds": [seeds[0], seeds[-1]]}, indent=1))
        else:
            print(mixing_table(results, methods, args.terrains))
        return 0
    if args.json:
        print(json.dumps({"returns": results, "seeds": [seeds[0], seeds[-1]]}, indent=1))
    else:
        print(table(results, args.methods, args.terrains))
    return 0


if __name__ == "__main__":
    sys.exit(main())
