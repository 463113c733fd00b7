#!/usr/bin/env python3
"""Evaluate the shipped policies: the paper's Table 1, caves, speed, tactile patterns, one report.

    python3 scripts/evaluate.py generalization                          # every method, T1..T8
    python3 scripts/evaluate.py generalization --methods M1 M2 --terrains T1 T2 --episodes 5
    python3 scripts/evaluate.py generalization --json > table.json
    python3 scripts/evaluate.py generalization --methods adaptive M1 M5 --terrains P1 P2   # phase 2's terrains
    python3 scripts/evaluate.py mixing      # one-hot Adaptors against the softmax mixture (the ablation)
    python3 scripts/evaluate.py touch --terrains P1 P2 --episodes 40   # the Adaptors with touch and with its mean
    python3 scripts/evaluate.py caves --cave-seeds 0 1 --methods adaptive scripted_sidewinding --json
    python3 scripts/evaluate.py patches --episodes 40   # each library gait alone vs the per-patch oracle, P1..
    python3 scripts/evaluate.py speed       # simulator speed beside the paper's Table 3
    python3 scripts/evaluate.py tactile     # taxel-by-time images of the scripted gaits (Fig. 2)
    python3 scripts/evaluate.py all         # everything, into results/REPORT.md (--quick: small)
    python3 scripts/evaluate.py generalization --methods adaptive --policy adaptive=out/train/adaptive_seed0/policy

A method is a /local_nav policy name (scripted_<gait>, adaptive, sac, cpg, dr, tac, rj) or a
library gait M1..M6. Each runs in the env it was trained in (its manifest's; CobraCPG-v0 for
the scripted gaits) with the evaluation terrain swapped in, on episodes with fixed reset
seeds (--seeds, default 30000..: neither the trainers' selection seeds 10000.. nor the
held-out test seeds 20000.. of the manifests). Cells run in parallel processes (--workers).
--json prints {"returns": {METHOD: {TERRAIN: {"mean": x, "std": x, "n": n}}}}; otherwise a
markdown table. ``mixing`` measures how far the Adaptors' gait weights are from one gait per
joint (one-hot: entropy 0) toward the average gait (entropy log m), the paper's softmax
ablation ({"mixing": {METHOD: {TERRAIN: {"entropy_over_log_m", "max_weight", "return", "n", "returns"}}}},
returns in episode order).
``touch`` runs the Adaptors on the same episodes as they are and with the taxel history replaced by
its mean ({"touch": {METHOD: {TERRAIN: {"as_is", "mean_touch"}}}}, returns in episode order).
Returns are on the 0.5 s policy step (RJ's 0.1 s steps: r1 weighted by 0.2). ``caves`` runs each
method across each cave through the stack's cores in process (cobra_bringup.evaluation.caves; --json:
{"runs": [{"cave_seed", "method", "success", "time_s", "path_m", "falls"}]}); ``all`` runs every
step and writes REPORT.md (cobra_bringup.evaluation.run_all, README "Evaluation"). ``--policy NAME=DIR``
(generalization, mixing, touch, caves) runs the policy folder DIR (a run's ``policy/``, before or
instead of shipping it) as NAME, the other methods as shipped. ``caves`` writes each run to
out/caves unless --out says where (results/caves/ holds the report's runs, which only ``all``
writes: a cave run on a draft worlds.yaml or with other planner parameters never lands among
them). ``--wave NAME=RESULT`` (generalization) adds the method NAME: the steered wave that a
CMA-ES search found (``train.py wave``'s result.json; learning/wave_search.py). ``patches``
runs, on the patchwork terrains (P1.. by default, and the held-out T7 and T8) in the Adaptors'
env, each gait of --library alone and the per-patch oracle that knows which curriculum terrain
each patch is (cobra_bringup.evaluation.patches): phase 2's premise is that no single gait comes within 10 %
of the oracle. Where the library has its two gaits, the tilt switch (learning/oracle.TILT_SWITCH:
no map, the body's tilt alone) runs beside them.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from _bootstrap import ROOT, bootstrap

LIBRARY = [f"M{i}" for i in range(1, 7)]
LEARNED = LIBRARY + ["cpg", "dr", "rj", "tac", "sac", "adaptive", "adaptive_softmax", "residual_T1", "residual_T2",
                     "residual_T3", "residual_T4", "residual_T6", "wave_T3", "wave_T5", "sidewave_T3",
                     "residual_sidewave_T3", "residual_T6_offset_T1"]
SCRIPTED = ["scripted_sidewinding", "scripted_lateral_rolling", "scripted_helical_rolling", "scripted_tumbling"]
MIXING = ["adaptive", "sac", "adaptive_softmax"]
# Fig. 10's methods, and residual_T1 (/local_nav's default before sac, the fastest in the caves then)
CAVES = ["rj", "cpg", "dr", "sac", "adaptive", "scripted_sidewinding", "residual_T1"]
DEFAULT_CAVES_OUT = ROOT / "out" / "caves"


def speed_or_tactile(args) -> int:
    """speed: the simulator's real-time factor at 0-207 taxels beside the paper's Table 3
    (cobra_bringup.benchmarks.sim, as bench.py sim); tactile: the taxel-by-time images of each scripted
    gait on flat ground and on the slope (Fig. 2), into --report (default results/)/figures."""
    bootstrap()
    if args.what == "speed":
        from types import SimpleNamespace
        from cobra_bringup.benchmarks.sim import bench_sim
        from cobra_bringup.evaluation.report import speed_table
        seconds, repeats = (0.5, 1) if args.quick else (10.0, 5)
        print(f"simulator speed: {seconds} s of sim time x {repeats} repeats per configuration "
              f"(about {1 if args.quick else 4} min)", file=sys.stderr)
        out = bench_sim(SimpleNamespace(seconds=seconds, repeats=repeats, terrain="T2", json=args.json))
        print(json.dumps(out, indent=1) if args.json else speed_table(out))
        return 0
    from cobra_bringup.evaluation import figures
    from cobra_bringup.evaluation.run_all import tactile_patterns
    folder = (args.report or ROOT / "results") / "figures"
    folder.mkdir(parents=True, exist_ok=True)
    seconds = 1.0 if args.quick else 6.0
    print(f"tactile patterns: 4 gaits x 2 grounds x {2 + seconds:.0f} s of sim time (under a minute)", file=sys.stderr)
    figures.tactile_patterns(tactile_patterns(seconds), folder / "tactile_patterns.png")
    print(f"wrote {folder / 'tactile_patterns.png'}")
    return 0


def use_policies(p, specs) -> None:
    """--policy NAME=DIR: a folder (under out/) with the shipped policies linked in and NAME
    linked to DIR, named by COBRA_POLICIES (cobra_local_nav.library.policies_dir) for this
    process and the workers it spawns."""
    if not specs:
        return
    import atexit
    import os
    import shutil
    import tempfile
    from cobra_local_nav.library import POLICIES_ENV, linked_policies
    chosen = {}
    for spec in specs:
        name, sep, folder = spec.partition("=")
        if not sep or name not in LEARNED or not (Path(folder) / "manifest.json").is_file():
            p.error(f"--policy {spec!r}: expected NAME=DIR with NAME one of {LEARNED} and DIR a policy "
                    "folder (manifest.json + weights.safetensors, e.g. a run's policy/)")
        chosen[name] = Path(folder).resolve()
    (ROOT / "out").mkdir(exist_ok=True)
    root = Path(tempfile.mkdtemp(prefix="policies_", dir=ROOT / "out"))
    atexit.register(shutil.rmtree, root, ignore_errors=True)       # the links, not what they name
    os.environ[POLICIES_ENV] = str(linked_policies(root, chosen))
    print(f"policies: {', '.join(f'{n} from {f}' for n, f in chosen.items())}, the others shipped", file=sys.stderr)


def planner_params(p, specs) -> dict:
    """--planner-param NAME=VALUE (repeatable): planner parameters in place of config/planner.yaml's
    for the cave runs, each a NavConfig field in its range (cobra_planner.navigator.PARAMETERS), the value
    as YAML."""
    import yaml
    from cobra_planner.navigator import PARAMETERS, check_parameters
    out = {}
    for spec in specs or []:
        name, sep, value = spec.partition("=")
        if not sep or name not in PARAMETERS:
            p.error(f"--planner-param {spec!r}: expected NAME=VALUE with NAME one of {sorted(PARAMETERS)}")
        out[name] = yaml.safe_load(value)
    try:
        check_parameters(out)
    except ValueError as exc:
        p.error(f"--planner-param: {exc}")
    return out


def caves(p, args) -> int:
    """Each method from one corner of each cave to the opposite one (cobra_bringup.evaluation.caves)."""
    if not 1 <= args.workers <= 64 or not 1.0 <= args.time_limit <= 36_000 or min(args.cave_seeds or [0]) < 0:
        p.error("--workers in 1..64, --time-limit in 1..36000 sim s, --cave-seeds >= 0")
    bootstrap()
    from cobra_bringup.evaluation.caves import ORACLES
    oracles = list(ORACLES)
    methods = args.methods or CAVES
    # a cave run is /local_nav's policy; the softmax ablation is not one of its names
    cave_methods = [m for m in SCRIPTED + LEARNED + oracles if m != "adaptive_softmax"]
    bad = [m for m in methods if m not in cave_methods]
    if bad:
        p.error(f"--methods: {bad} are not cave methods (/local_nav policies, or the oracles on patched caves); "
                f"choose from {cave_methods}")
    from cobra_sim.worlds import seed_list
    args.cave_seeds = args.cave_seeds or seed_list("cave_eval")
    use_policies(p, args.policy)
    from cobra_bringup.evaluation.caves import run_job, write_run
    from cobra_bringup.evaluation.pool import finished, spawn_pool
    from cobra_local_nav.policy_registry import PolicyError, make_policy
    from cobra_sim.worlds import world_config
    if set(methods) & set(oracles) and "patches" not in world_config()["cave"]:
        p.error(f"--methods {oracles}: the per-patch oracles need cave floors with patches (worlds.yaml "
                "cave.patches; e.g. COBRA_WORLDS=results/cave_patches/worlds_draft.yaml)")
    for m in methods:                          # refuse an unloadable policy before the runs
        try:
            make_policy("adaptive" if m in oracles else m)
        except PolicyError as exc:
            p.error(f"--methods {m}: {exc}")
    planner = planner_params(p, args.planner_param)
    jobs = [(s, m, args.time_limit, planner) for s in args.cave_seeds for m in methods]
    print(f"{len(jobs)} cave runs on {args.workers} processes (at most {args.time_limit:.0f} sim s each; "
          f"about {len(jobs) * args.time_limit / 30 / args.workers / 60:.0f} min at most, at ~30x real time)",
          file=sys.stderr)
    args.out.mkdir(parents=True, exist_ok=True)
    runs = []
    with spawn_pool(args.workers) as pool:
        for run in finished(pool, run_job, jobs, lambda r: f"{r['method']} in cave {r['cave_seed']}: {r['reason']} "
                            f"after {r['time_s']:.0f} s, {r['path_m']:.0f} m"):
            write_run(args.out, run)
            runs.append({key: run[key] for key in ("cave_seed", "method", "success", "time_s", "path_m", "falls")})
    runs.sort(key=lambda r: (r["cave_seed"], methods.index(r["method"])))
    if args.json:
        print(json.dumps({"runs": runs, "time_limit_s": args.time_limit}, indent=1))
    else:
        from cobra_bringup.evaluation.caves import cave_table
        print(cave_table(runs, methods))
    return 0


def patches(p, args) -> int:
    """Each gait of --library alone against the per-patch oracle on the patchwork terrains
    (cobra_bringup.evaluation.patches): issue 18's premise, measured before any training."""
    if args.methods or args.against or args.winners:
        p.error("patches: the methods are the --library gaits, the two oracles and the tilt switch; --methods, --against and "
                "--winners are for generalization")
    bootstrap()
    from cobra_local_nav.library import NEXT_LIBRARY, policies_dir
    from cobra_sim.worlds import adaptation_terrain_names, patchwork_names, seed_range
    library = args.library or list(NEXT_LIBRARY)
    missing = [g for g in library if not (policies_dir() / g / "manifest.json").is_file()]
    terrains = args.terrains or adaptation_terrain_names()
    bad = [t for t in terrains if t not in patchwork_names()]
    if missing or bad or not 1 <= args.episodes <= 1000 or not 1 <= args.workers <= 64 or args.seeds < 0:
        p.error(f"patches: --library gaits must be shipped (not: {missing}), --terrains among the patchworks "
                f"{patchwork_names()} (not: {bad}), --episodes in 1..1000, --workers in 1..64, --seeds >= 0")
    import numpy as np
    from cobra_bringup.evaluation.generalization import paired_table, table
    from cobra_bringup.evaluation.pool import by_cell, episodes_json, run_jobs
    from cobra_bringup.evaluation.patches import ORACLES, patch_cell, premise_table, switches_for
    from cobra_local_nav.learning.episodes import episode_pairs, summary
    terrain_seeds = tuple(args.terrain_seeds) if args.terrain_seeds else seed_range("terrain_eval")
    seeds = episode_pairs(args.seeds, args.episodes, terrain_seeds)
    methods = list(library) + list(ORACLES) + switches_for(library)
    jobs = [(m, t, seeds, tuple(library)) for m in methods for t in terrains]
    print(f"{len(jobs)} cells x {args.episodes} episodes on {args.workers} processes", file=sys.stderr)
    results = by_cell(run_jobs(patch_cell, jobs, args.workers, lambda o: f"{o[0]} on {o[1]}: {np.mean(o[2]):.1f}"),
                      summary)
    if args.json:
        print(episodes_json("returns", results, seeds, terrain_seeds, library=library))
    else:
        print(table(results, methods, terrains), paired_table(results, methods, terrains, "oracle"),
              premise_table(results, library, terrains), sep="\n\n")
    return 0


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("what", choices=["generalization", "mixing", "touch", "caves", "patches", "speed", "tactile",
                                    "all"])
    p.add_argument("--quick", action="store_true", help="all, speed, tactile: a small version (a smoke test)")
    p.add_argument("--report", type=Path, default=None,
                   help="all: folder of REPORT.md and its figures (default results/; --quick: out/report_quick)")
    p.add_argument("--methods", nargs="+", help="default: every method (generalization); "
                   f"{' '.join(MIXING)} (mixing)")
    p.add_argument("--terrains", nargs="+", help="default: T1..T8 (worlds.yaml terrains); the phase-2 "
                   "terrains P1.. on request")
    p.add_argument("--episodes", type=int, default=None, help="episodes per cell (default 10; all: 40, the "
                   "least a paired claim may rest on)")
    p.add_argument("--seeds", type=int, default=30_000, help="first reset seed (episodes use seed, seed+1, ...)")
    p.add_argument("--terrain-seeds", nargs=2, type=int, metavar=("FIRST", "LAST"),
                   help="generalization, mixing: the heightfields, an inclusive range; episode k runs on "
                   "FIRST + (k mod count) with reset seed --seeds + k (default: the held-out terrain_eval "
                   "of worlds.yaml seeds)")
    p.add_argument("--against", metavar="METHOD",
                   help="generalization: also print each method's paired difference from METHOD on the "
                   "same episodes (± its standard error; bold at 2 standard errors or more)")
    p.add_argument("--winners", action="store_true",
                   help="generalization: also print each terrain's best method and its paired lead over the "
                   "runner-up (the terrain design's measure; COBRA_WORLDS=draft.yaml evaluates a draft worlds.yaml)")
    p.add_argument("--workers", type=int, default=2, help="parallel processes")
    p.add_argument("--cave-seeds", nargs="+", type=int, default=None,
                   help="caves: the caves (default: cave_eval of worlds.yaml seeds, caves 0-4)")
    p.add_argument("--time-limit", type=float, default=900.0,
                   help="caves: sim seconds before a run counts as failed")
    p.add_argument("--planner-param", action="append", metavar="NAME=VALUE",
                   help="caves: a planner parameter in place of config/planner.yaml's (repeatable), "
                        "e.g. pass_beyond=true")
    p.add_argument("--out", type=Path, default=DEFAULT_CAVES_OUT,
                   help="caves: folder for each run's trajectory (CSV) and gait selection")
    p.add_argument("--policy", action="append", metavar="NAME=DIR",
                   help="generalization, mixing, touch, caves: run the policy folder DIR as NAME (repeatable)")
    p.add_argument("--wave", action="append", metavar="NAME=RESULT",
                   help="generalization: run the CMA-ES wave of RESULT (train.py wave's result.json) as the "
                   "method NAME (repeatable)")
    p.add_argument("--library", nargs="+", metavar="GAIT",
                   help="patches: the gait library, one gait per curriculum terrain (default: the new one, "
                   "cobra_local_nav.library.NEXT_LIBRARY)")
    p.add_argument("--json", action="store_true")
    args = p.parse_args(argv)
    if args.episodes is None:
        args.episodes = 40 if args.what == "all" and not args.quick else 10
    args.waves = {}
    for spec in args.wave or []:
        name, sep, path = spec.partition("=")
        if args.what != "generalization" or not sep or not name or name in SCRIPTED + LEARNED or not Path(path).is_file():
            p.error(f"--wave {spec!r}: expected NAME=RESULT for generalization, with a NAME of its own and RESULT "
                    "a wave search's result.json")
        args.waves[name] = str(Path(path).resolve())
    if args.policy and args.what not in ("generalization", "mixing", "touch", "caves"):
        p.error(f"--policy is for generalization, mixing, touch and caves (the report is of the shipped policies), "
                f"not {args.what}")
    if args.planner_param and args.what != "caves":
        p.error(f"--planner-param is for caves, not {args.what}")
    if args.what == "caves":
        return caves(p, args)
    if args.what == "patches":
        return patches(p, args)
    if args.library:
        p.error("--library is for patches")
    if args.what in ("speed", "tactile"):
        return speed_or_tactile(args)
    if args.what == "all":
        if not 1 <= args.episodes <= 1000 or not 1 <= args.workers <= 64 or args.methods or args.terrains:
            p.error("all: --episodes in 1..1000, --workers in 1..64; --methods and --terrains are for the single steps")
        args.report = args.report or (ROOT / "out" / "report_quick" if args.quick else ROOT / "results")
        bootstrap()
        from cobra_sim.worlds import seed_list
        args.cave_seeds = args.cave_seeds or seed_list("cave_eval")
        args.terrain_seeds = args.terrain_seeds or None
        args.cave_methods = CAVES
        from cobra_bringup.evaluation.run_all import run_all
        return run_all(args, SCRIPTED + LEARNED, ROOT, "python3 scripts/evaluate.py " + " ".join(argv or sys.argv[1:]))
    if args.methods is None:                   # with --wave and no --methods: the waves alone
        args.methods = [] if args.waves else SCRIPTED + LEARNED if args.what == "generalization" else list(MIXING)
    if args.what in ("mixing", "touch") and not set(args.methods) <= set(MIXING):
        p.error(f"{args.what}: --methods must be among {MIXING} (the Adaptors)")
    bad = [m for m in args.methods if m not in SCRIPTED + LEARNED]
    args.methods += [m for m in args.waves if m not in args.methods]
    if bad:
        p.error(f"--methods: unknown {bad}; choose from {SCRIPTED + LEARNED}")
    if not 1 <= args.episodes <= 1000 or not 1 <= args.workers <= 64 or args.seeds < 0:
        p.error("--episodes in 1..1000, --workers in 1..64, --seeds >= 0")
    if args.terrain_seeds and not 0 <= args.terrain_seeds[0] <= args.terrain_seeds[1]:
        p.error(f"--terrain-seeds: expected 0 <= FIRST <= LAST, got {args.terrain_seeds}")
    if args.against and (args.what != "generalization" or args.against not in args.methods):
        p.error(f"--against: a method of --methods, for generalization (got {args.against!r})")
    bootstrap()
    use_policies(p, args.policy)
    from cobra_bringup.evaluation.generalization import (cell, mixing_cell, mixing_table, paired_table, table,
                                                         touch_cell, touch_table, winners_table)
    from cobra_bringup.evaluation.pool import by_cell, episodes_json, run_jobs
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
    from cobra_local_nav.learning.episodes import episode_pairs, summary
    from cobra_sim.worlds import seed_range
    terrain_seeds = tuple(args.terrain_seeds) if args.terrain_seeds else seed_range("terrain_eval")
    train = seed_range("terrain_train")
    if terrain_seeds[0] <= train[1] and train[0] <= terrain_seeds[1]:
        print(f"warning: --terrain-seeds {terrain_seeds[0]} {terrain_seeds[1]} overlap the training fields "
              f"{train[0]}..{train[1]} (worlds.yaml seeds): the policies may have trained on them", file=sys.stderr)
    seeds = episode_pairs(args.seeds, args.episodes, terrain_seeds)
    jobs = [(m, t, seeds, args.waves.get(m)) for m in methods for t in args.terrains]
    print(f"{len(jobs)} cells x {args.episodes} episodes on {args.workers} processes "
          f"(about {len(jobs) * args.episodes * (4.0 if args.what == 'touch' else 2.0) / args.workers / 60:.0f} min "
          f"at ~2 s an episode{', each run twice' if args.what == 'touch' else ''})", file=sys.stderr)
    worker, say = {
        "generalization": (cell, lambda o: f"{o[0]} on {o[1]}: {np.mean(o[2]):.1f}"),
        "mixing": (mixing_cell, lambda o: f"{o[0]} on {o[1]}: weight entropy {o[2]['entropy_over_log_m']:.2f} log m"),
        "touch": (touch_cell, lambda o: f"{o[0]} on {o[1]}: {np.mean(o[2]['as_is']):.1f} as is, "
                  f"{np.mean(o[2]['mean_touch']):.1f} with mean touch")}[args.what]
    outs = run_jobs(worker, jobs, args.workers, say)
    results = by_cell(outs, summary) if args.what == "generalization" else by_cell(outs)
    if args.what in ("touch", "mixing"):
        if args.json:
            print(episodes_json(args.what, results, seeds, terrain_seeds))
        else:
            print((touch_table if args.what == "touch" else mixing_table)(results, methods, args.terrains))
        return 0
    if args.json:
        print(episodes_json("returns", results, seeds, terrain_seeds))
    else:
        print(table(results, args.methods, args.terrains))
        if args.against:
            print()
            print(paired_table(results, args.methods, args.terrains, args.against))
        if args.winners:
            print()
            print(winners_table(results, methods, args.terrains))
    return 0


if __name__ == "__main__":
    sys.exit(main())
