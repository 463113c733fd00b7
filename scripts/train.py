#!/usr/bin/env python3
"""Train the local-navigation policies (cobra_local_nav.learning).

    python3 scripts/train.py gaits --terrain T1                  # M1: SAC on T1 (phase 1)
    python3 scripts/train.py gaits --terrain T3 --workers 2      # two Ray rollout workers
    python3 scripts/train.py gaits --terrain T3 --resume         # carry on a killed run
    python3 scripts/train.py gaits --terrain T1 --ship           # and install it as M1

Hyperparameters come from the package's config/train_<what>.yaml (or --config); the run
folder (--out, default out/train/<what>_<terrain>_seed<seed>) keeps the exact config, the
commit, progress.csv, TensorBoard events (tb/), checkpoints/ and, at the end, policy/
(weights.safetensors + manifest.json). --ship copies policy/ and the curves into the
shipped policies folder (ros_ws/src/cobra_local_nav/policies/M<i>/). --workers 0 collects in
this process; N > 0 starts N Ray actors on this machine (bound to 127.0.0.1), and --address
HOST:PORT joins an existing Ray cluster instead (the only case where traffic leaves loopback).
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _bootstrap import ROOT, bootstrap  # noqa: E402

CURRICULUM = [f"T{i}" for i in range(1, 7)]
POLICIES = ROOT / "ros_ws" / "src" / "cobra_local_nav" / "policies"


def parse(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("what", choices=["gaits"], help="gaits: phase 1, one SAC agent per curriculum terrain")
    p.add_argument("--terrain", required=True, help="curriculum terrain T1..T6")
    p.add_argument("--terrain-seed", type=int, default=0)
    p.add_argument("--steps", type=int, help="env steps (default: the config's total_steps)")
    p.add_argument("--workers", type=int, default=0, help="Ray rollout workers (0: in this process)")
    p.add_argument("--address", help="HOST:PORT of an existing Ray cluster to join")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", type=Path, help="run folder")
    p.add_argument("--config", type=Path, help="training YAML (default: the package's config/train_<what>.yaml)")
    p.add_argument("--resume", action="store_true", help="resume the run folder's last checkpoint")
    p.add_argument("--ship", action="store_true", help="copy the trained policy into the shipped policies folder")
    p.add_argument("--no-progress", action="store_true", help="no progress bar (log files only)")
    args = p.parse_args(argv)
    if args.terrain not in CURRICULUM:
        p.error(f"--terrain: phase 1 trains on the curriculum terrains {CURRICULUM}, got {args.terrain!r}")
    if args.steps is not None and args.steps < 1:
        p.error("--steps must be >= 1")
    if args.workers < 0 or args.workers > 64:
        p.error("--workers must be in 0..64")
    if args.address and not re.fullmatch(r"[\w.\-]+:\d{1,5}", args.address):
        p.error(f"--address: expected HOST:PORT, got {args.address!r}")
    if args.seed < 0 or args.terrain_seed < 0:
        p.error("--seed and --terrain-seed must be >= 0")
    return p, args


def plot_curves(run: Path, out_png: Path, title: str) -> None:
    import csv
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = list(csv.DictReader(open(run / "progress.csv")))
    steps = [int(r["env_steps"]) for r in rows]
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(steps, [float(r["return_mean"]) for r in rows], label="training episodes (last 20)")
    ev = [(s, float(r["eval_return"])) for s, r in zip(steps, rows) if r["eval_return"] not in ("", "nan")]
    if ev:
        ax.plot(*zip(*ev), "o-", label="evaluation (deterministic, 5 fixed goals)")
    ax.set_xlabel("env steps (0.5 s each)")
    ax.set_ylabel("episode return (r1 + r2)")
    ax.set_title(title)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out_png, dpi=100)
    plt.close(fig)


def main(argv=None) -> int:
    parser, args = parse(argv)
    bootstrap()
    import numpy as np
    import yaml
    from cobra_local_nav.learning.policy_io import git_commit, save_policy
    from cobra_local_nav.learning.trainer import TrainConfig, train
    from cobra_joint_ctrl.share import share_file
    cfg_path = args.config or share_file("cobra_local_nav", "config", f"train_{args.what}.yaml")
    try:
        raw = yaml.safe_load(Path(cfg_path).read_text())
        unknown = set(raw) - {"env", "train"}
        if unknown:
            raise ValueError(f"unknown top-level keys {sorted(unknown)}")
        cfg = TrainConfig.from_dict(raw["train"])
    except (OSError, yaml.YAMLError, ValueError, TypeError, KeyError) as exc:
        parser.error(f"--config {cfg_path}: {exc}")
    if args.steps is not None:
        cfg.total_steps = args.steps
    env_spec = {"id": raw["env"]["id"], "kwargs": {**raw["env"].get("kwargs", {}),
                                                   "terrain": args.terrain, "terrain_seed": args.terrain_seed}}
    scripted_returns = {}
    if cfg.warmup == "auto":
        # The teacher of the warm start: the scripted gait that scores best on this terrain,
        # measured on the evaluation episodes (the same ones the trained Mi is judged on).
        from cobra_local_nav.gaits import gait_names
        from cobra_local_nav.learning.evaluate import run_episodes, scripted
        from cobra_local_nav.learning.rollout import make_env
        env = make_env(env_spec)
        seeds = [10_000 + i for i in range(cfg.eval_episodes)]
        for g in gait_names():
            scripted_returns[g] = float(np.mean([e["return"] for e in run_episodes(env, scripted(g), seeds)]))
        env.close()
        cfg.warmup = "scripted_" + max(scripted_returns, key=scripted_returns.get)
        print(f"scripted gaits on {args.terrain}: " + ", ".join(f"{g} {r:.1f}" for g, r in scripted_returns.items())
              + f"; teacher {cfg.warmup}", flush=True)
    run = args.out or ROOT / "out" / "train" / f"{args.what}_{args.terrain}_seed{args.seed}"
    run.mkdir(parents=True, exist_ok=True)
    (run / "commit.txt").write_text(git_commit(ROOT) + "\n")
    shutil.copy(cfg_path, run / "config.yaml")
    print(f"training {args.what} on {args.terrain} for {cfg.total_steps} env steps, {args.workers} workers; "
          f"run folder {run}", flush=True)
    try:
        result = train(run, env_spec, cfg, seed=args.seed, workers=args.workers, address=args.address,
                       resume=args.resume, progress=not args.no_progress)
    except FileNotFoundError as exc:
        parser.error(str(exc))
    except KeyboardInterrupt:
        print(f"\ninterrupted: resume with --resume --out {run}", file=sys.stderr)
        return 130
    sac, counters = result["sac"], result["counters"]
    index = CURRICULUM.index(args.terrain) + 1
    manifest = {"name": f"M{index}", "kind": "gait", "terrains": [args.terrain], "steps": counters["env_steps"],
                "seed": args.seed, "final_eval_return": result["final_eval_return"],
                "obs_dim": result["obs_dim"], "act_dim": result["act_dim"], "hidden": list(cfg.sac.hidden),
                "env": env_spec, "wall_s": round(counters["wall_s"], 1), "workers": args.workers,
                "worker_restarts": result["worker_restarts"], "teacher": cfg.warmup,
                "scripted_returns": scripted_returns}
    save_policy(run / "policy", sac.actor.state_dict(), manifest)
    plot_curves(run, run / "curves.png", f"M{index} on {args.terrain}")
    print(json.dumps({k: manifest[k] for k in ("name", "steps", "final_eval_return", "wall_s")}), flush=True)
    if args.ship:
        dest = POLICIES / f"M{index}"
        shutil.rmtree(dest, ignore_errors=True)
        shutil.copytree(run / "policy", dest)
        for f in ("progress.csv", "curves.png", "config.yaml"):
            shutil.copy(run / f, dest / f)
        print(f"shipped to {dest}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
