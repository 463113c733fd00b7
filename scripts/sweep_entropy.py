#!/usr/bin/env python3
"""Sweep the Adaptors' target entropy (discrete SAC's ``target_entropy_fraction`` x log m).

    python3 scripts/sweep_entropy.py                                  # 0.1, 0.3, 0.6, 0.9
    python3 scripts/sweep_entropy.py --fractions 0.2 0.5 --learn-steps 2000 --seeds 0 1 --jobs 2

Each point trains decSAC (config/train_adaptors_dec.yaml with the fraction replaced) for the
config's warm-up (start_steps) plus ``--learn-steps`` env steps in its own run folder under
--out, ``--jobs`` points at a time (each in one process), then the table
``results/adaptor_entropy_sweep.csv`` gets, per fraction and seed: the mean, best and last
evaluation returns after the warm-up (the trainer's selection episodes, seeds 10000..), the
last temperature and the last mean entropy per head (in units of log m). A fraction whose
temperature ran away shows it in the alpha column. ``--init-alpha`` replaces the config's
initial temperature, ``--config`` the config itself.
"""

from __future__ import annotations

import argparse
import csv
import math
import subprocess
import sys
import time
from pathlib import Path

from _bootstrap import ROOT, bootstrap


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--fractions", type=float, nargs="+", default=[0.1, 0.3, 0.6, 0.9])
    p.add_argument("--learn-steps", type=int, default=4000, help="env steps after the warm-up")
    p.add_argument("--jobs", type=int, default=1, help="points trained at a time (one core each)")
    p.add_argument("--seeds", type=int, nargs="+", default=[0])
    p.add_argument("--init-alpha", type=float, help="initial temperature (default: the config's)")
    p.add_argument("--config", type=Path, help="decSAC training YAML (default: config/train_adaptors_dec.yaml)")
    p.add_argument("--out", type=Path, default=ROOT / "out" / "sweep_entropy")
    p.add_argument("--table", type=Path, default=ROOT / "results" / "adaptor_entropy_sweep.csv")
    args = p.parse_args(argv)
    if any(not 0.0 < f < 1.0 for f in args.fractions):
        p.error("--fractions must lie in (0, 1)")
    if args.learn_steps < 100:
        p.error("--learn-steps must be >= 100")
    if args.jobs < 1:
        p.error("--jobs must be >= 1")
    if args.init_alpha is not None and not args.init_alpha > 0.0:
        p.error("--init-alpha must be > 0")
    bootstrap()
    import yaml
    from cobra_common.share import share_file
    path = args.config or Path(share_file("cobra_local_nav", "config", "train_adaptors_dec.yaml"))
    try:
        base = yaml.safe_load(path.read_text())
        discrete = dict(base["train"]["discrete"])
    except (OSError, yaml.YAMLError, KeyError, TypeError) as exc:
        p.error(f"--config {path}: {exc}")
    if args.init_alpha is not None:
        discrete["init_alpha"] = args.init_alpha
    steps = int(base["train"]["start_steps"]) + args.learn_steps
    points = [(frac, seed) for frac in args.fractions for seed in args.seeds]
    running, rows = {}, []

    def finish(proc) -> None:
        frac, seed, run = running.pop(proc)
        if proc.returncode != 0:
            print(f"fraction {frac:g}, seed {seed} failed (exit {proc.returncode}; {run}/train.log); "
                  "the row is left out and the sweep goes on", file=sys.stderr)
            return
        log = list(csv.DictReader(open(run / "progress.csv")))
        evals = [float(r["eval_return"]) for r in log                  # the learnt actor's, after the warm-up
                 if r["eval_return"] not in ("", "nan") and int(r["env_steps"]) > steps - args.learn_steps]
        last = log[-1]
        rows.append({"fraction": frac, "seed": seed, "steps": steps,
                     "mean_eval_return": round(sum(evals) / len(evals), 3) if evals else "",
                     "best_eval_return": round(max(evals), 3) if evals else "",
                     "last_eval_return": round(evals[-1], 3) if evals else "",
                     "alpha": last["alpha"], "entropy_over_log_m": round(float(last["entropy"]) / math.log(6), 3)})
        print(f"fraction {frac:g}, seed {seed}: done, {rows[-1]}", flush=True)

    for frac, seed in points:
        while len(running) >= args.jobs:              # wait for a free slot
            done = [proc for proc in running if proc.poll() is not None]
            for proc in done:
                finish(proc)
            if not done:
                time.sleep(2.0)
        run = args.out / f"f{frac:g}_seed{seed}"
        run.mkdir(parents=True, exist_ok=True)
        cfg = {**base, "train": {**base["train"], "total_steps": steps,
                                 "eval_every": max(500, args.learn_steps // 4), "checkpoint_every": steps,
                                 "discrete": {**discrete, "target_entropy_fraction": frac}}}
        (run / "sweep.yaml").write_text(yaml.safe_dump(cfg))
        print(f"fraction {frac:g}, seed {seed}: training {steps} steps -> {run}", flush=True)
        with open(run / "train.log", "w") as log:
            proc = subprocess.Popen([sys.executable, str(ROOT / "scripts" / "train.py"), "adaptors", "--config",
                                     str(run / "sweep.yaml"), "--out", str(run), "--seed", str(seed),
                                     "--workers", "0", "--no-progress"], stdout=log, stderr=subprocess.STDOUT)
        running[proc] = (frac, seed, run)
    while running:
        proc = next(iter(running))
        proc.wait()
        finish(proc)
    rows.sort(key=lambda r: (r["fraction"], r["seed"]))
    args.table.parent.mkdir(parents=True, exist_ok=True)
    with open(args.table, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]) if rows else ["fraction"])
        w.writeheader()
        w.writerows(rows)
    for r in rows:
        print(r)
    print(f"wrote {args.table}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
