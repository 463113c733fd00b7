#!/usr/bin/env python3
"""The residual recipe over steered sidewinding on T3 and T5 (T3_sidewinding.yaml,
T5_sidewinding.yaml), where residual_T1 (the same recipe, trained on T1) is only level with the
best scripted gait. For each run folder (T3_sw, T5_sw): the selection returns along training
(20 episodes, training fields), and on the held-out fields of its terrain, 40 paired episodes
(heldout_T3_T5.json, written by

    python3 scripts/evaluate.py generalization --methods M3 M5 --policy M3=<the T3 run's exported policy> \\
        --policy M5=<the T5 run's> --terrains T3 T5 --episodes 40 --workers 2 --json \\
        > results/residual_gaits/heldout_T3_T5.json

where M3 and M5 only label the two runs' best actors), against every scripted gait (results/heldout_baseline/library.json) and
residual_T1 (across_terrains.json) on the same episodes.
Run: .venv/bin/python results/residual_gaits/over_sidewinding.py
"""

import csv
import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
from cobra_local_nav.learning.episodes import paired

base = json.loads((HERE.parent / "heldout_baseline" / "library.json").read_text())["returns"]
across = json.loads((HERE / "across_terrains.json").read_text())["returns"]
for t, mi in (("T3", "M3"), ("T5", "M5")):
    run = HERE / f"{t}_sw"
    if not (run / "progress.csv").is_file():
        continue
    rows = list(csv.DictReader(open(run / "progress.csv")))
    evals = {int(r["env_steps"]): float(r["eval_return"]) for r in rows if r["eval_return"] not in ("", "nan")}
    print(f"{t}, over sidewinding: {rows[-1]['env_steps']} env steps, {float(rows[-1]['wall_s']) / 3600:.2f} h")
    print("  selection: " + ", ".join(f"{s // 1000}k {v:.1f}" for s, v in sorted(evals.items())))
    # (the best actor when each was measured: T3 at 100k steps (its 90k actor), again at 120k
    # (heldout_T3_120k.json, the same command for M3 alone); T5 at 40k (its 30k actor))
    for held in (HERE / "heldout_T3_T5.json", HERE / f"heldout_{t}_120k.json"):
        if not held.is_file():
            continue
        data = json.loads(held.read_text())
        cell = data["returns"][mi][t]
        print(f"  held-out {t}, {held.name} ({cell['n']} paired episodes): {cell['mean']:.1f} ± {cell['sem']:.1f}")
        refs = [(s.removeprefix("scripted_"), base[s][t]) for s in base if s.startswith("scripted_")]
        for name, ref in refs + [("residual_T1", across["residual_T1"][t])]:
            d = paired(cell["returns"], ref["returns"])
            print(f"    against {name} {ref['mean']:.1f}: ratio {d['ratio']:.2f}, {d['diff']:+.1f} ± {d['sem']:.1f} "
                  f"(z {d['z']:.1f})")
