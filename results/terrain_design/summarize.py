#!/usr/bin/env python3
"""The scripted gait x terrain matrix of the terrain design, from evaluate.py's JSON files
(merged cell by cell; a later file's cell replaces an earlier one's), with each terrain's best
gait and its paired lead over the runner-up. Usage:

    .venv/bin/python results/terrain_design/summarize.py A.json [B.json ...] [--terrains T1 E6 ...]

The files here: draft3.json (12 candidates, 20 episodes, before tumbling was steered along its
axis), tumbling_T.json (steered tumbling on T1-T8, 40 episodes), draft3_40.json (the
candidates confirmed at 40 episodes). With results/heldout_baseline/library.json first, the
table is the current T1-T8 with the steered tumbling in place of the old one.
"""

import argparse
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

from cobra_bringup.evaluation.generalization import table, winners_table

p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
p.add_argument("files", nargs="+", type=Path)
p.add_argument("--terrains", nargs="+", default=None)
args = p.parse_args()
merged: dict = {}
for f in args.files:
    data = json.loads(f.read_text())
    for method, cells in data["returns"].items():
        if method.startswith("scripted_"):
            merged.setdefault(method, {}).update(cells)
methods = list(merged)
terrains = args.terrains or sorted({t for cells in merged.values() for t in cells}, key=lambda t: (t[0], int(t[1:])))
n = {merged[m][t]["n"] for m in methods for t in terrains if t in merged[m]}
print(f"{', '.join(str(f) for f in args.files)}: {sorted(n)} episodes per cell\n")
print(table(merged, methods, terrains))
print()
print(winners_table(merged, methods, terrains))
