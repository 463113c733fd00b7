#!/usr/bin/env python3
"""The paired table of README.md beside this file: the run's 10k actor (M4) on 40 held-out T4
episodes (fields 100000-100039, reset seeds 30000-30039) against steered sidewinding (T4's best
scripted gait) and residual_T1 (where the run started), all in heldout_T4_10k_actor.json.
Run: .venv/bin/python results/residual_gaits/T4_from_T1/summarize.py"""

import json
from pathlib import Path

from cobra_local_nav.learning.episodes import paired

HERE = Path(__file__).resolve().parent
data = json.loads((HERE / "heldout_T4_10k_actor.json").read_text())
assert data["terrain_seeds"] == [100000, 100039] and data["seeds"] == [30000, 30039]
cells = {m: data["returns"][m]["T4"] for m in ("M4", "scripted_sidewinding", "residual_T1")}
print(f"the 10k actor: {cells['M4']['mean']:.1f} ± {cells['M4']['sem']:.1f} on {cells['M4']['n']} episodes")
print("| against | its return | ratio | paired difference |\n|---|---|---|---|")
for other in ("scripted_sidewinding", "residual_T1"):
    d = paired(cells["M4"]["returns"], cells[other]["returns"])
    print(f"| {other} | {cells[other]['mean']:.1f} ± {cells[other]['sem']:.1f} | {d['ratio']:.2f} | "
          f"{d['diff']:+.1f} ± {d['sem']:.1f} (z {d['z']:.1f}) |")
