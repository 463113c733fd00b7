#!/usr/bin/env python3
"""The tables of docs/residual_gaits.md "The new library": the six gaits of a library (default:
cobra_local_nav.library.LIBRARY_WAVE_T3) and the three scripted gaits that win a curriculum
terrain, each on T1-T6's 40 held-out episodes (fields 100000-100039, reset seeds 30000-30039),
from heldout_library_40.json (evaluate.py generalization, the command in README.md here) and
any ``--cells`` files of the same episodes (e.g. heldout_sidewave_T3_40.json); ``--data`` puts
another run in heldout_library_40.json's place (e.g. session 43's 160-episode cells in
``lib160/``, whose first 40 episodes are these).
Per terrain: its own gait against the best scripted gait (the 1.15x target) and against the
best other gait of the library (the diagonal: "holds" at 2 paired standard errors or more).
Run: .venv/bin/python results/library/summarize.py [--library G1 .. G6] [--data FILE] [--cells FILE ...]"""

import argparse
import json
from pathlib import Path

from cobra_bringup.evaluation.generalization import table
from cobra_local_nav.learning.episodes import paired
from cobra_local_nav.library import LIBRARY_WAVE_T3

HERE = Path(__file__).resolve().parent
SCRIPTED = ["scripted_sidewinding", "scripted_lateral_rolling", "scripted_tumbling"]
TERRAINS = [f"T{i}" for i in range(1, 7)]

p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
p.add_argument("--library", nargs=6, default=list(LIBRARY_WAVE_T3), metavar="GAIT", help="M1..M6, one per T1..T6")
p.add_argument("--cells", nargs="*", type=Path, default=[], help="more cells on the same episodes")
p.add_argument("--data", type=Path, default=HERE / "heldout_library_40.json", help="the first file of cells")
args = p.parse_args()
data = json.loads(args.data.read_text())
r = data["returns"]
for path in args.cells:
    more = json.loads(path.read_text())
    assert more["terrain_seeds"] == data["terrain_seeds"] and more["seeds"] == data["seeds"], path
    for method, cells in more["returns"].items():
        r.setdefault(method, {}).update(cells)
assert data["terrain_seeds"] == [100000, 100039] and data["seeds"][0] == 30000, "the held-out episodes"
print(f"{data['seeds'][1] - data['seeds'][0] + 1} episodes a cell (fields {data['terrain_seeds'][0]}-"
      f"{data['terrain_seeds'][1]}, reset seeds {data['seeds'][0]}-{data['seeds'][1]})\n")
library = args.library
print(table(r, library + SCRIPTED, TERRAINS))
print("\n| terrain | its gait | best scripted | ratio | paired difference | best other library gait | "
      "paired difference | diagonal |\n|---|---|---|---|---|---|---|---|")
held = 0
for own, t in zip(library, TERRAINS):
    best = max((m for m in SCRIPTED if t in r.get(m, {})), key=lambda m: r[m][t]["mean"])
    other = max((m for m in library if m != own), key=lambda m: r[m][t]["mean"])
    d, e = paired(r[own][t]["returns"], r[best][t]["returns"]), paired(r[own][t]["returns"], r[other][t]["returns"])
    verdict = "holds" if e["z"] >= 2 else "level" if e["z"] > -2 else "fails"
    held += verdict == "holds"
    print(f"| {t} | {own} ({r[own][t]['mean']:.1f}) | {best} ({r[best][t]['mean']:.1f}) | {d['ratio']:.2f} | "
          f"{d['diff']:+.1f} ± {d['sem']:.1f} (z {d['z']:.1f}) | {other} ({r[other][t]['mean']:.1f}) | "
          f"{e['diff']:+.1f} ± {e['sem']:.1f} (z {e['z']:.1f}) | {verdict} |")
print(f"\nThe diagonal holds on {held} of 6.")
