#!/usr/bin/env python3
"""Three tries at starting a T2 gait from residual_T1 (results/residual_gaits/from_T1.yaml; each
folder holds its run's config and progress.csv). residual_T1 already scores 1.53x steered
sidewinding on held-out T2 fields; a T2 gait must beat it there for the library's diagonal.
Prints what each try changed, its selection returns (20 episodes, training fields; step 0 is
residual_T1 itself) and how the temperature and entropy moved after the warm start.
init_log_std resets a teacher's spread only since v3 (the trainer's sac.reset_log_std): v1 and v2
started with residual_T1's own spread (entropy -14 at the warm start, v3 -0.3).
Outcome: none beat its start; each fell within 1k steps of the warm start and none came back
above residual_T1 (v2 and v3 were stopped early).
Run: .venv/bin/python results/residual_gaits/finetune_T2/summarize.py
"""

import csv
import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
TEACHER = 123.2        # residual_T1 on these selection episodes (each run's step-0 candidate)
for run in sorted(p for p in HERE.iterdir() if p.is_dir()):
    train = json.loads((run / "config.json").read_text())["train"]
    rows = list(csv.DictReader(open(run / "progress.csv")))
    evals = {int(r["env_steps"]): float(r["eval_return"]) for r in rows if r["eval_return"] not in ("", "nan")}
    print(f"{run.name}: warmup_noise {train['warmup_noise']}, warmup_entropy {train['warmup_entropy']}, "
          f"actor_lr {train['sac'].get('actor_lr') or train['sac']['lr']}, init_log_std {train['sac']['init_log_std']}; "
          f"{rows[-1]['env_steps']} env steps")
    print("  selection: step 0 " + f"{TEACHER:.1f}, " + ", ".join(f"{s // 1000}k {v:.1f}" for s, v in sorted(evals.items())))
    print("  after the warm start (env steps: training return, alpha, entropy): "
          + "; ".join(f"{r['env_steps']}: {float(r['return_mean']):.0f}, {float(r['alpha']):.3f}, {float(r['entropy']):.1f}"
                      for r in rows[4:10]))
