#!/usr/bin/env python3
"""Sweep the Adaptors' target entropy (discrete SAC's ``target_entropy_fraction`` x log m).

    python3 scripts/sweep_entropy.py                                  # 0.1, 0.3, 0.6, 0.9
    python3 scripts/sweep_entropy.py --fractions 0.2 0.5 --steps 3000 --seeds 0 1

Each point trains decSAC (config/train_adaptors_dec.yaml with the fraction replaced) for
``--steps`` env steps in its own run folder under --out, then the table
``results/adaptor_entropy_sweep.csv`` gets, per fraction and seed: the best and last
evaluation returns, the last temperature and the last mean entropy per head (in units of
log m). A fraction whose temperature ran away shows it in the alpha column.
"""

from __future__ import annotations

import argparse
import csv
import math
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _bootstrap import ROOT, bootstrap  # noqa: E402


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--fractions", type=float, nargs="+", default=[0.1, 0.3, 0.6, 0.9])
    p.add_argument("--steps", type=int, default=4000)
    p.add_argument("--seeds", type=int, nargs="+", default=[0])
    p.add_argument("--out", type=Path, default=ROOT / "out" / "sweep_entropy")
    p.add_argument("--table", type=Path, default=ROOT / "results" / "adaptor_entropy_sweep.csv")
    args = p.parse_args(argv)
    if any(not 0.0 < f < 1.0 for f in args.fractions):
        p.error("--fractions must lie in (0, 1)")
    if args.steps < 100:
        p.error("--steps must be >= 100")
    bootstrap()
    import yaml
    from cobra_joint_ctrl.share import share_file
    base = yaml.safe_load(Path(share_file("cobra_local_nav", "config", "train_adaptors_dec.yaml")).read_text())
    rows = []
    for frac in args.fractions:
        for seed in args.seeds:
            run = args.out / f"f{frac:g}_seed{seed}"
            run.mkdir(parents=True, exist_ok=True)
            cfg = {**base, "train": {**base["train"], "total_steps": args.steps, "eval_every": max(500, args.steps // 4),
                                     "checkpoint_every": args.steps,
                                     "discrete": {**base["train"]["discrete"], "target_entropy_fraction": frac}}}
            (run / "sweep.yaml").write_text(yaml.safe_dump(cfg))
            print(f"fraction {frac:g}, seed {seed}: training {args.steps} steps -> {run}", flush=True)
            rc = subprocess.run([sys.executable, str(ROOT / "scripts" / "train.py"), "adaptors", "--config",
                                 str(run / "sweep.yaml"), "--out", str(run), "--seed", str(seed), "--no-progress"]).returncode
            if rc != 0:
                print(f"  failed (exit {rc}); the row is left out and the sweep goes on", file=sys.stderr)
                continue
            log = list(csv.DictReader(open(run / "progress.csv")))
            evals = [float(r["eval_return"]) for r in log if r["eval_return"] not in ("", "nan")]
            last = log[-1]
            rows.append({"fraction": frac, "seed": seed, "steps": args.steps,
                         "best_eval_return": round(max(evals), 3) if evals else "",
                         "last_eval_return": round(evals[-1], 3) if evals else "",
                         "alpha": last["alpha"], "entropy_over_log_m": round(float(last["entropy"]) / math.log(6), 3)})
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
