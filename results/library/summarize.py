#!/usr/bin/env python3
"""The tables of docs/residual_gaits.md "The new library": the six gaits of the new library
(cobra_local_nav.library.NEXT_LIBRARY) and the three scripted gaits that win a curriculum
terrain, each on T1-T6's 40 held-out episodes (fields 100000-100039, reset seeds 30000-30039),
all in heldout_library_40.json (evaluate.py generalization, the command in README.md here).
Per terrain: its own gait against the best scripted gait (the 1.15x target) and against the
best other gait of the library (the diagonal), as paired differences.
Run: .venv/bin/python results/library/summarize.py"""

import json
from pathlib import Path

from cobra_bringup.evaluation.generalization import table
from cobra_local_nav.learning.episodes import paired
from cobra_local_nav.library import NEXT_LIBRARY

HERE = Path(__file__).resolve().parent
SCRIPTED = ["scripted_sidewinding", "scripted_lateral_rolling", "scripted_tumbling"]
TERRAINS = [f"T{i}" for i in range(1, 7)]
data = json.loads((HERE / "heldout_library_40.json").read_text())
assert data["terrain_seeds"] == [100000, 100039] and data["seeds"] == [30000, 30039]
r = data["returns"]
print(table(r, list(NEXT_LIBRARY) + SCRIPTED, TERRAINS))
print("\n| terrain | its gait | best scripted | ratio | paired difference | best other library gait | "
      "paired difference | diagonal |\n|---|---|---|---|---|---|---|---|")
for own, t in zip(NEXT_LIBRARY, TERRAINS):
    best = max(SCRIPTED, key=lambda m: r[m][t]["mean"])
    other = max((m for m in NEXT_LIBRARY if m != own), key=lambda m: r[m][t]["mean"])
    d, e = paired(r[own][t]["returns"], r[best][t]["returns"]), paired(r[own][t]["returns"], r[other][t]["returns"])
    verdict = "holds" if e["z"] >= 2 else "level" if e["z"] > -2 else "fails"
    print(f"| {t} | {own} ({r[own][t]['mean']:.1f}) | {best} ({r[best][t]['mean']:.1f}) | {d['ratio']:.2f} | "
          f"{d['diff']:+.1f} ± {d['sem']:.1f} (z {d['z']:.1f}) | {other} ({r[other][t]['mean']:.1f}) | "
          f"{e['diff']:+.1f} ± {e['sem']:.1f} (z {e['z']:.1f}) | {verdict} |")
