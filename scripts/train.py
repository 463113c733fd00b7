#!/usr/bin/env python3
"""Train the local-navigation policies (cobra_local_nav.learning).

    python3 scripts/train.py gaits --terrain T1                  # M1: SAC on T1 (phase 1)
    python3 scripts/train.py gaits --terrain T3 --workers 2      # two Ray rollout workers
    python3 scripts/train.py gaits --terrain T3 --workers 8 --address 10.0.0.5:6379   # on a cluster
    python3 scripts/train.py gaits --terrain T3 --resume         # carry on a killed run
    python3 scripts/train.py gaits --terrain T1 --ship           # and install it as M1
    python3 scripts/train.py adaptors --arch dec --ship          # phase 2: decSAC -> "adaptive"
    python3 scripts/train.py adaptors --arch central --ship      # the centralized SAC -> "sac"
    python3 scripts/train.py adaptors --mixing softmax           # the softmax-mixture ablation
    python3 scripts/train.py baseline --method dr --ship         # CPG, DR, RJ or Tac
    python3 scripts/train.py wave --terrain T3 --base lateral_rolling   # CMA-ES: T3's own wave
    python3 scripts/train.py wave --terrain P5 --base sidewinding       # a phase-2 terrain's own wave

Hyperparameters come from the package's config/train_<job>.yaml (or --config); the run
folder (--out, default out/train/<name>_seed<seed>) keeps the exact config, the commit,
progress.csv, TensorBoard events (tb/), checkpoints/ and, at the end, policy/
(weights.safetensors + manifest.json, with the returns on held-out test episodes). --ship
copies policy/ and the curves into the shipped policies folder
(ros_ws/src/cobra_local_nav/policies/<name>/). --workers 0 collects in
this process; N > 0 starts N Ray actors on this machine (bound to 127.0.0.1), and --address
HOST:PORT joins an existing Ray cluster instead (the only case where traffic leaves loopback):
the job ships the workspace's code to it, sends the Ray token if one is set up, and places
the workers on nodes with --worker-resource NAME if given (README "Training on a cluster").
A cluster that can't run the job ends the run with exit 2 and a message that says why.
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import sys
from pathlib import Path

from _bootstrap import ROOT, bootstrap

CURRICULUM = [f"T{i}" for i in range(1, 7)]
POLICIES = ROOT / "ros_ws" / "src" / "cobra_local_nav" / "policies"


BASELINES = ["cpg", "dr", "rj", "tac"]


def parse(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("what", choices=["gaits", "adaptors", "baseline", "wave"],
                   help="gaits: phase 1 (one SAC agent per curriculum terrain); adaptors: phase 2; "
                        "baseline: the paper's baselines; wave: CMA-ES over a steered gait's wave on a "
                        "terrain (learning/wave_search.py: a residual gait's base_offset)")
    p.add_argument("--base", default="sidewinding", help="wave: the scripted gait the search starts from")
    p.add_argument("--over", default=None, metavar="GAIT",
                   help="wave: search the base_offset of this shipped residual gait, its trained actor on top "
                        "(--base is then that gait's own base)")
    p.add_argument("--generations", type=int, default=20, help="wave: CMA-ES generations")
    p.add_argument("--popsize", type=int, default=10, help="wave: candidates per generation")
    p.add_argument("--episodes", type=int, default=8, help="wave: episodes per candidate and generation")
    p.add_argument("--scan", type=float, metavar="STEP",
                   help="wave: instead of searching, measure the preset's sensitivity to each wave field: "
                   "+-STEP on one field at a time, paired with the preset on --episodes episodes (scan.csv)")
    p.add_argument("--sigma0", type=float, default=0.1,
                   help="wave: CMA-ES's first step size, in units of each wave field's half range")
    p.add_argument("--stds", type=float, nargs=7, metavar="F",
                   help="wave: a factor on --sigma0 per field (R_yaw R_pitch kappa psi omega delta yaw_offset): "
                   "small where --scan found a sharp field")
    p.add_argument("--export", metavar="NAME",
                   help="wave: instead of searching, write the wave of --searches as the policy folder NAME "
                        "(--out, default out/wave/NAME; --ship copies it into the shipped policies)")
    p.add_argument("--searches", type=Path, nargs="+", metavar="DIR",
                   help="wave --export: search folders in order, each carried on from the last (its --x0): the "
                        "last one's mean is the wave, their logs its curve")
    p.add_argument("--x0", type=Path, metavar="RESULT_JSON",
                   help="wave: start at a previous search's wave (its result.json, or a wave policy folder such as "
                        "a shipped one) instead of the preset, to carry that search on (give it another --seed: "
                        "new episodes)")
    p.add_argument("--terrain", help="gaits: the curriculum terrain T1..T6")
    p.add_argument("--arch", choices=["dec", "central", "state"],
                   help="adaptors: decentralized actors (decSAC, the default), one centralized actor (SAC), or "
                        "heads over the robot state alone (an ablation); "
                        "with --config, the config's adaptors key says it, and --arch must agree")
    p.add_argument("--mixing", choices=["onehot", "softmax"], default="onehot",
                   help="adaptors: a one-hot gait choice per joint, or the softmax-mixture ablation")
    p.add_argument("--method", choices=BASELINES, help="baseline: which one")
    p.add_argument("--terrain-seed", type=int, default=None,
                   help="train on this one heightfield (the policies shipped before the held-out protocol "
                        "used 0); default: a fresh field per episode from worlds.yaml seeds.terrain_train")
    p.add_argument("--steps", type=int, help="env steps (default: the config's total_steps)")
    p.add_argument("--workers", type=int, default=0, help="Ray rollout workers (0: in this process)")
    p.add_argument("--address", help="HOST:PORT of an existing Ray cluster to join (README \"Training on a cluster\")")
    p.add_argument("--worker-resource", metavar="NAME",
                   help="place each Ray rollout worker on a node that offers one unit of this custom resource "
                        "(ray start --resources '{\"NAME\": K}')")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", type=Path, help="run folder")
    p.add_argument("--config", type=Path, help="training YAML (default: the package's config/train_<job>.yaml)")
    p.add_argument("--resume", action="store_true", help="resume the run folder's last checkpoint")
    p.add_argument("--resume-from", type=Path, metavar="CKPT",
                   help="restart from a compact checkpoint (a run's compact/ folder, e.g. committed under "
                        "results/), into --out: the counters and the curve carry on, the replay from its sample")
    p.add_argument("--ship", action="store_true", help="copy the trained policy into the shipped policies folder")
    p.add_argument("--no-progress", action="store_true", help="no progress bar (log files only)")
    args = p.parse_args(argv)
    if args.what == "wave" and not (args.generations >= 1 and args.popsize >= 2 and args.episodes >= 1
                                    and 0 < args.sigma0 <= 1 and (args.scan is None or 0 < args.scan <= 1)
                                    and (args.stds is None or all(0 < v <= 10 for v in args.stds))):
        p.error("wave: --generations >= 1, --popsize >= 2, --episodes >= 1, 0 < --sigma0 <= 1, 0 < --scan <= 1, "
                "0 < --stds <= 10")
    if args.export is not None and not (args.what == "wave" and args.searches
                                        and re.fullmatch(r"[A-Za-z][\w\-]{0,40}", args.export)):
        p.error("--export NAME (letters, digits, _ and -) is for wave, with --searches DIR [DIR ...]")
    if args.searches and args.export is None:
        p.error("--searches is for wave --export")
    if args.what == "gaits" and args.terrain not in CURRICULUM:
        p.error(f"--terrain: phase 1 trains on the curriculum terrains {CURRICULUM}, got {args.terrain!r}")
    if args.export is not None and args.terrain is not None:
        p.error("wave --export: the terrain is the searches' own, not --terrain")
    if args.what not in ("gaits", "wave") and args.terrain is not None:
        p.error("--terrain is for gaits; the adaptors and baselines train on their config's terrains")
    if args.what == "baseline" and args.method is None:
        p.error(f"baseline: --method is required ({BASELINES})")
    if args.resume and args.resume_from:
        p.error("--resume (the run folder's own checkpoint) or --resume-from CKPT, not both")
    if args.resume_from and not (args.resume_from / "state.json").is_file():
        p.error(f"--resume-from {args.resume_from}: not a compact checkpoint (a run's compact/ folder, "
                "with sac.pt, replay.npz and state.json)")
    if args.steps is not None and args.steps < 1:
        p.error("--steps must be >= 1")
    if args.workers < 0 or args.workers > 64:
        p.error("--workers must be in 0..64")
    if args.address and not re.fullmatch(r"[\w.\-]+:\d{1,5}", args.address):
        p.error(f"--address: expected HOST:PORT, got {args.address!r}")
    if (args.address or args.worker_resource) and args.workers == 0:
        p.error("--address and --worker-resource are for Ray rollout workers: give --workers N (N >= 1)")
    if args.worker_resource is not None and not re.fullmatch(r"[A-Za-z_][\w\-]{0,63}", args.worker_resource):
        p.error(f"--worker-resource: a Ray resource name (letters, digits, _ and -), got {args.worker_resource!r}")
    if args.seed < 0 or (args.terrain_seed is not None and args.terrain_seed < 0):
        p.error("--seed and --terrain-seed must be >= 0")
    return p, args


def job(args) -> tuple[str, str, str]:
    """(policy name, manifest kind, config name) of the job the arguments ask for."""
    if args.what == "gaits":
        return f"M{CURRICULUM.index(args.terrain) + 1}", "gait", "train_gaits.yaml"
    if args.what == "adaptors":
        if args.mixing == "softmax":
            return "adaptive_softmax", "adaptors", "train_adaptors_softmax.yaml"
        arch = args.arch or "dec"
        return ("adaptive" if arch == "dec" else "sac"), "adaptors", f"train_adaptors_{arch}.yaml"
    return args.method, "baseline", f"train_baseline_{args.method}.yaml"


def wave(parser, args) -> int:
    """CMA-ES over the steered ``--base`` gait's wave on ``--terrain``'s training fields."""
    from cobra_local_nav.gaits import gait_names
    from cobra_local_nav.learning.wave_search import SearchConfig, scan, search
    from cobra_sim.worlds import adaptation_terrain_names, seed_range
    if args.export is not None:
        from cobra_local_nav.learning.wave_search import export_offset, export_wave
        dest = args.out or ROOT / "out" / "wave" / args.export
        try:
            over = json.loads((Path(args.searches[-1]) / "result.json").read_text())["config"].get("over")
            if over and len(args.searches) > 1:
                raise ValueError("a search under a trained gait is exported alone")
            manifest = (export_offset(args.searches[0], dest, args.export) if over
                        else export_wave(args.searches, dest, args.export))
        except (OSError, ValueError, KeyError) as exc:
            parser.error(f"--searches: {exc}")
        print(json.dumps({k: manifest[k] for k in ("name", "terrains", "episodes", "steps", "wall_s")}
                         | {"folder": str(dest)}))
        if args.ship:
            shutil.rmtree(POLICIES / args.export, ignore_errors=True)
            shutil.copytree(dest, POLICIES / args.export)
            print(f"shipped to {POLICIES / args.export}")
        return 0
    # a curriculum terrain's own wave, or a phase-2 terrain's: the single gait that its premise must beat
    searchable = CURRICULUM + adaptation_terrain_names()
    if args.terrain not in searchable:
        parser.error(f"--terrain: a wave searches on a curriculum or phase-2 terrain {searchable}, got {args.terrain!r}")
    if args.over is not None:
        from cobra_local_nav.library import policies_dir
        from cobra_local_nav.policy_files import PolicyFileError, load_policy
        try:
            kwargs = load_policy(policies_dir() / args.over, {"kind": "gait"})[1]["env"]["kwargs"]
        except (PolicyFileError, KeyError, TypeError) as exc:
            parser.error(f"--over: {args.over!r} is no shipped gait ({exc})")
        if kwargs.get("action") != "residual":
            parser.error(f"--over: {args.over!r} is no residual gait (its action is {kwargs.get('action')!r})")
        args.base = kwargs["base_gait"]
    if args.base not in gait_names():
        parser.error(f"--base: unknown gait {args.base!r}; choose one of {gait_names()}")
    x0 = None
    if args.x0 is not None:
        from cobra_local_nav.learning.wave_search import load_wave
        try:
            base, x0 = load_wave(args.x0)
        except ValueError as exc:
            parser.error(f"--x0: {exc}")
        if base != args.base:
            parser.error(f"--x0: {args.x0} is a wave over {base!r}, not --base {args.base!r}")
        x0 = tuple(float(v) for v in x0)
    try:
        cfg = SearchConfig(terrain=args.terrain, base_gait=args.base, generations=args.generations,
                           popsize=args.popsize, episodes=args.episodes, sigma0=args.sigma0,
                           seed=args.seed, stds=tuple(args.stds) if args.stds else None, x0=x0,
                           over=args.over).check()
    except ValueError as exc:
        parser.error(str(exc))
    out = args.out or ROOT / "out" / "wave" / f"{args.terrain}_{args.over or args.base}_seed{args.seed}"
    if args.scan is not None:
        print(f"the {args.base} preset on {args.terrain}, each wave field at +-{args.scan} (of its half range), "
              f"{cfg.episodes} paired episodes each; folder {out}", flush=True)
        scan(cfg, out, seed_range("terrain_train"), args.scan)
        return 0
    print(f"CMA-ES over the {args.base} wave" + (f" under {args.over}'s actor" if args.over else "") + f" on {args.terrain}: {cfg.generations} generations x {cfg.popsize} "
          f"candidates x {cfg.episodes} episodes (about {cfg.generations * (cfg.popsize + 1) * cfg.episodes * 2 / 60:.0f} "
          f"min at ~2 s an episode); folder {out}", flush=True)
    result = search(cfg, out, seed_range("terrain_train"))
    print(json.dumps({"x": [round(v, 3) for v in result["x"]], "best_draw": round(result["best_draw"]["return"], 2),
                      "use": "a residual run's env kwargs base_offset"}))
    return 0


def main(argv=None) -> int:
    parser, args = parse(argv)
    bootstrap()
    if args.what == "wave":
        return wave(parser, args)
    import yaml
    from cobra_common.share import share_file
    from cobra_local_nav.learning import jobs
    from cobra_local_nav.learning.cluster import ClusterError, connect
    from cobra_local_nav.learning.trainer import train
    from cobra_local_nav.policy_files import git_commit
    name, kind, cfg_name = job(args)
    if args.what == "adaptors" and args.arch == "state" and args.config is None:
        parser.error("--arch state: the state-only ablation ships no config; give it one with --config "
                     "(results/adaptors_tilt_clone/clone_state.yaml is one)")
    if args.workers:
        try:            # before anything is measured or written: a cluster that can't run the job fails fast
            connect(args.address, args.workers, args.worker_resource)
        except ClusterError as exc:
            print(f"train.py: error: {exc}", file=sys.stderr)
            return 2
    cfg_path = args.config or share_file("cobra_local_nav", "config", cfg_name)
    try:
        raw, cfg = jobs.load_job_config(cfg_path)
    except (OSError, yaml.YAMLError, ValueError, TypeError, KeyError) as exc:
        parser.error(f"--config {cfg_path}: {exc}")
    if args.what == "adaptors" and cfg.algo == "discrete_sac":
        if args.arch is not None and cfg.adaptors != args.arch:
            parser.error(f"--arch {args.arch}, but --config {cfg_path} trains adaptors: {cfg.adaptors}")
        if args.mixing == "onehot":
            name = "adaptive" if cfg.adaptors == "dec" else "sac"      # the policy it is: the config's actor
    if args.steps is not None:
        cfg.total_steps = args.steps
    env_spec = jobs.env_spec_of(raw, args.terrain, args.terrain_seed)
    terrains = "+".join(jobs.terrains_of(env_spec))
    teacher_returns = {}
    if env_spec["kwargs"].get("base_gait") == "auto":
        # A residual gait's base: the scripted gait that scores best here, measured on the
        # selection episodes (training fields), as the warm-up teacher of warmup: auto is.
        best, teacher_returns = jobs.best_scripted(env_spec, cfg.eval_episodes)
        env_spec["kwargs"]["base_gait"] = best.removeprefix("scripted_")
        print(f"base candidates on {terrains}: " + ", ".join(f"{c} {r:.1f}" for c, r in teacher_returns.items())
              + f"; base {best}", flush=True)
    if cfg.warmup in ("auto", "auto_library"):
        try:
            cfg.warmup, teacher_returns = jobs.pick_teacher(env_spec, cfg.warmup, cfg.eval_episodes)
        except ValueError as exc:              # PolicyFileError: missing, corrupt, mismatched
            parser.error(f"warmup {cfg.warmup}: {exc}")
        print(f"teacher candidates on {terrains}: " + ", ".join(f"{c} {r:.1f}" for c, r in teacher_returns.items())
              + f"; teacher {cfg.warmup}", flush=True)
    run = args.out or ROOT / "out" / "train" / f"{name}_seed{args.seed}"
    run.mkdir(parents=True, exist_ok=True)
    (run / "commit.txt").write_text(git_commit(ROOT) + "\n")
    shutil.copy(cfg_path, run / "config.yaml")
    print(f"training {name} on {terrains} for {cfg.total_steps} env steps, {args.workers} workers; "
          f"run folder {run}", flush=True)
    try:
        result = train(run, env_spec, cfg, seed=args.seed, workers=args.workers, address=args.address,
                       resume=args.resume, progress=not args.no_progress, resume_from=args.resume_from,
                       resource=args.worker_resource)
    except FileNotFoundError as exc:
        parser.error(str(exc))
    except ClusterError as exc:
        kept = (f"; its last checkpoint is whole: --resume --out {run} carries on"
                if (run / "checkpoints").is_dir() else "")
        print(f"train.py: error: {exc}{kept}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"\ninterrupted: resume with --resume --out {run}", file=sys.stderr)
        return 130
    manifest = jobs.export_policy(run, result, cfg, env_spec, name, kind, args.seed, args.workers, teacher_returns)
    print(jobs.summary(manifest), flush=True)
    if args.ship:
        jobs.ship(run, POLICIES / name)
        print(f"shipped to {POLICIES / name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
