#!/usr/bin/env python3
"""residual_T1 (trained on T1 only) on every terrain, held-out fields, against the best scripted
gait of each terrain on the same episodes (from results/heldout_baseline/library.json, which
ran the same (field, reset seed) pairs). from across_terrains.json beside this file:

    python3 scripts/evaluate.py generalization --methods residual_T1 M1 \\
        --policy M1=<the T1 run exported at 110k steps> --terrains T1 T2 T3 T4 T5 T6 T7 T8 \\
        --episodes 40 --workers 2 --json > results/residual_gaits/across_terrains.json

("M1" there labels the same run's actor at 110k steps, selection 150.0 at step 100k; the
shipped residual_T1 is its actor at step 60k.) Run: .venv/bin/python results/residual_gaits/across_terrains.py
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
from cobra_local_nav.learning.episodes import paired

base = json.loads((HERE.parent / "heldout_baseline" / "library.json").read_text())
new = json.loads((HERE / "across_terrains.json").read_text())
assert new["terrain_seeds"] == base["terrain_seeds"] and new["seeds"] == base["seeds"], "not the same episodes"
scripted = [m for m in base["returns"] if m.startswith("scripted_")]
print(f"held-out fields {new['terrain_seeds']}, {new['returns']['residual_T1']['T1']['n']} paired episodes per cell\n")
print("| terrain | best scripted | residual_T1 (60k) | ratio | z | same run, 110k | ratio | z |\n|---|---|---|---|---|---|---|---|")
for t in sorted(new["returns"]["residual_T1"]):
    best = max(scripted, key=lambda s: base["returns"][s][t]["mean"])
    ref = base["returns"][best][t]
    cells = []
    for m in ("residual_T1", "M1"):
        c = new["returns"][m][t]
        d = paired(c["returns"], ref["returns"])
        cells.append(f"{c['mean']:.1f} ± {c['sem']:.1f} | {d['ratio']:.2f} | {d['z']:.1f}")
    print(f"| {t} | {best.removeprefix('scripted_')} {ref['mean']:.1f} ± {ref['sem']:.1f} | {' | '.join(cells)} |")
