#!/usr/bin/env python3
"""Gaits of their own for T2 and T4: the residual recipe from zero on each terrain
(config/train_gaits_residual.yaml, base_gait auto: steered sidewinding on both), the question
being whether a terrain's own gait beats residual_T1 there (the library's diagonal). For each
run folder (T2_own, T4_own): the selection returns along training (20 episodes, training
fields), and its best actor on the held-out fields of its terrain, 40 paired episodes
(heldout_T2_T4.json, written by

    python3 scripts/evaluate.py generalization --methods M2 M4 --policy M2=<the T2 run's exported policy> \\
        --policy M4=<the T4 run's> --terrains T2 T4 --episodes 40 --workers 2 --json \\
        > results/residual_gaits/heldout_T2_T4.json

where M2 and M4 only label the two runs' best actors, at 90k steps; heldout_T2_120k.json is the
same command for M2 on T2 alone, with the T2 run's actor at 120k), against every scripted gait
(results/heldout_baseline/library.json) and residual_T1 (across_terrains.json) on the same
episodes. Run: .venv/bin/python results/residual_gaits/own_gaits.py
"""

import csv
import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
from cobra_local_nav.learning.episodes import paired

base = json.loads((HERE.parent / "heldout_baseline" / "library.json").read_text())
across = json.loads((HERE / "across_terrains.json").read_text())
held = HERE / "heldout_T2_T4.json"
data = json.loads(held.read_text()) if held.is_file() else None
if data is not None:
    assert data["terrain_seeds"] == base["terrain_seeds"] == across["terrain_seeds"], "not the same fields"
    assert data["seeds"] == base["seeds"] == across["seeds"], "not the same reset seeds"
for t, mi in (("T2", "M2"), ("T4", "M4")):
    run = HERE / f"{t}_own"
    if (run / "progress.csv").is_file():
        rows = list(csv.DictReader(open(run / "progress.csv")))
        evals = {int(r["env_steps"]): float(r["eval_return"]) for r in rows if r["eval_return"] not in ("", "nan")}
        print(f"{t}, its own gait: {rows[-1]['env_steps']} env steps, {float(rows[-1]['wall_s']) / 3600:.2f} h")
        print("  selection: " + ", ".join(f"{s // 1000}k {v:.1f}" for s, v in sorted(evals.items())))
    later = HERE / f"heldout_{t}_120k.json"    # the same run's actor at 120k (the same command, M2 on T2 alone)
    if later.is_file():
        cell = json.loads(later.read_text())["returns"][mi][t]
        ref = across["returns"]["residual_T1"][t]
        d = paired(cell["returns"], ref["returns"])
        print(f"  held-out {t}, its actor at 120k ({cell['n']} paired episodes): {cell['mean']:.1f} ± {cell['sem']:.1f}; "
              f"against residual_T1 {ref['mean']:.1f}: ratio {d['ratio']:.2f}, {d['diff']:+.1f} ± {d['sem']:.1f} (z {d['z']:.1f})")
    if data is None or mi not in data["returns"]:
        continue
    cell = data["returns"][mi][t]
    print(f"  held-out {t}, its actor at 90k ({cell['n']} paired episodes): {cell['mean']:.1f} ± {cell['sem']:.1f}")
    refs = [(s.removeprefix("scripted_"), base["returns"][s][t]) for s in base["returns"] if s.startswith("scripted_")]
    for name, ref in refs + [("residual_T1", across["returns"]["residual_T1"][t])]:
        d = paired(cell["returns"], ref["returns"])
        print(f"    against {name} {ref['mean']:.1f}: ratio {d['ratio']:.2f}, {d['diff']:+.1f} ± {d['sem']:.1f} (z {d['z']:.1f})")
    for other in (m for m in data["returns"] if m != mi and t in data["returns"][m]):   # the other run's gait here
        d = paired(cell["returns"], data["returns"][other][t]["returns"])
        print(f"    against {other} (the other terrain's gait) {data['returns'][other][t]['mean']:.1f}: "
              f"ratio {d['ratio']:.2f}, {d['diff']:+.1f} ± {d['sem']:.1f} (z {d['z']:.1f})")
