#!/usr/bin/env python3
"""Evaluate the shipped policies (paper Table 1): returns of each method on each terrain.

    python3 scripts/evaluate.py generalization                          # every method, T1..T8
    python3 scripts/evaluate.py generalization --methods M1 M2 --terrains T1 T2 --episodes 5
    python3 scripts/evaluate.py generalization --json > table.json
    python3 scripts/evaluate.py generalization --methods adaptive M1 M5 --terrains P1 P2   # phase 2's terrains

A method is a /local_nav policy name (scripted_<gait>, adaptive, sac, cpg, dr, tac, rj) or a
library gait M1..M6. Each runs in the env it was trained in (its manifest's; CobraCPG-v0 for
the scripted gaits) with the evaluation terrain swapped in, on episodes with fixed reset
seeds (--seeds, default 30000..: neither the trainers' selection seeds 10000.. nor the
held-out test seeds 20000.. of the manifests). Cells run in parallel processes (--workers).
--json prints {"returns": {METHOD: {TERRAIN: {"mean": x, "std": x, "n": n}}}}; otherwise a
markdown table. Returns are on the 0.5 s policy step (RJ's 0.1 s steps: r1 weighted by 0.2). (The evaluation issue extends this script with caves, speed and tactile.)
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _bootstrap import bootstrap  # noqa: E402

TERRAINS = [f"T{i}" for i in range(1, 9)]
ADAPTATION = [f"P{i}" for i in range(1, 7)]     # phase 2's training terrains (worlds.yaml), on request
LIBRARY = [f"M{i}" for i in range(1, 7)]
LEARNED = LIBRARY + ["cpg", "dr", "rj", "tac", "sac", "adaptive", "adaptive_softmax"]
SCRIPTED = ["scripted_sidewinding", "scripted_lateral_rolling", "scripted_helical_rolling", "scripted_tumbling"]
EPISODE = {"episode_time": 30.0}


def cell(job: tuple) -> tuple:
    """(method, terrain, returns) of one method on one terrain."""
    method, terrain, seeds = job
    import torch
    torch.set_num_threads(1)
    from cobra_local_nav.learning.evaluate import run_episodes, scripted
    from cobra_local_nav.learning.rollout import RolloutWorker, flatten_obs, make_env
    if method.startswith("scripted_"):
        env = make_env({"id": "CobraCPG-v0", "kwargs": {"tactile": False, "terrain": terrain, **EPISODE}})
        eps = run_episodes(env, scripted(method.removeprefix("scripted_")), seeds)
    else:
        from cobra_local_nav.learning.policy_io import load_policy
        from cobra_local_nav.library import policies_dir
        tensors, manifest = load_policy(policies_dir() / method)
        kwargs = {k: v for k, v in manifest["env"]["kwargs"].items() if k not in ("terrain", "randomize")}
        spec = {"id": manifest["env"]["id"], "kwargs": {**kwargs, "terrain": terrain, "terrain_seed": 0, **EPISODE}}
        actor = manifest.get("actor", {"kind": "gaussian", "hidden": manifest["hidden"]})
        worker = RolloutWorker(spec, actor, seed=0)
        worker.set_weights(tensors, 0)
        space = worker.env.observation_space

        def policy(env, obs):
            return worker.env_action(worker.policy_action(flatten_obs(space, obs), deterministic=True))
        eps = run_episodes(worker.env, policy, seeds)
        # r1 is paid every step: an env with shorter steps (RJ: 0.1 s) sums it more often. Its
        # return is put on the 0.5 s step of the others: r1 x (step / 0.5 s) + r2.
        scale = float(kwargs.get("policy_dt", 0.5)) / 0.5
        return method, terrain, [e["r1"] * scale + e["r2"] for e in eps]
    return method, terrain, [e["return"] for e in eps]


def table(results: dict, methods, terrains) -> str:
    lines = ["| method | " + " | ".join(terrains) + " |", "|---" * (len(terrains) + 1) + "|"]
    for m in methods:
        row = []
        for t in terrains:
            c = results.get(m, {}).get(t)
            row.append("missing" if c is None else f"{c['mean']:.1f} ± {c['std']:.1f}")
        lines.append(f"| {m} | " + " | ".join(row) + " |")
    return "\n".join(lines)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("what", choices=["generalization"])
    p.add_argument("--methods", nargs="+", default=SCRIPTED + LEARNED)
    p.add_argument("--terrains", nargs="+", default=TERRAINS)
    p.add_argument("--episodes", type=int, default=10)
    p.add_argument("--seeds", type=int, default=30_000, help="first reset seed (episodes use seed, seed+1, ...)")
    p.add_argument("--workers", type=int, default=2, help="parallel processes")
    p.add_argument("--json", action="store_true")
    args = p.parse_args(argv)
    bad = [m for m in args.methods if m not in SCRIPTED + LEARNED]
    if bad:
        p.error(f"--methods: unknown {bad}; choose from {SCRIPTED + LEARNED}")
    bad = [t for t in args.terrains if t not in TERRAINS + ADAPTATION]
    if bad:
        p.error(f"--terrains: unknown {bad}; choose from {TERRAINS + ADAPTATION}")
    if not 1 <= args.episodes <= 1000 or not 1 <= args.workers <= 64 or args.seeds < 0:
        p.error("--episodes in 1..1000, --workers in 1..64, --seeds >= 0")
    bootstrap()
    import multiprocessing as mp
    import numpy as np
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
        for k, (m, t, returns) in enumerate(pool.imap_unordered(cell, jobs), 1):
            results.setdefault(m, {})[t] = {"mean": float(np.mean(returns)), "std": float(np.std(returns)),
                                            "n": len(returns)}
            print(f"[{k}/{len(jobs)}] {m} on {t}: {np.mean(returns):.1f} ({time.monotonic() - t0:.0f} s)",
                  file=sys.stderr, flush=True)
    if args.json:
        print(json.dumps({"returns": results, "seeds": [seeds[0], seeds[-1]]}, indent=1))
    else:
        print(table(results, args.methods, args.terrains))
    return 0


if __name__ == "__main__":
    sys.exit(main())
