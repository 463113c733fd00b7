#!/usr/bin/env python3
"""The level specialists on the held-out episodes (specialists.py heldout), paired with the
gait they were searched under on the same episodes (results/library/lib160/, whose cells they
share): per level terrain, each specialist's paired difference from that gait, and whether the
terrain's own specialist beats every other one there (the diagonal of the level block).
Run: .venv/bin/python results/level_specialists/compare.py FILE [FILE ...] [--over residual_T6] [--suffix S]"""

import argparse
import json
from pathlib import Path

from cobra_local_nav.learning.episodes import paired

ROOT = Path(__file__).resolve().parents[2]
LEVEL = ("T1", "T2", "T4", "T6")

p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
p.add_argument("files", nargs="+", type=Path)
p.add_argument("--over", default="residual_T6")
p.add_argument("--terrains", nargs="+", default=list(LEVEL), help="the columns (the diagonal: level terrains alone)")
p.add_argument("--suffix", default="", help="the specialists GAIT+Ti with this after it (specialists.py heldout --suffix)")
args = p.parse_args()
r: dict = {}
for path in args.files:
    data = json.loads(path.read_text())
    assert data["terrain_seeds"] == [100000, 100039] and data["seeds"][0] == 30000, path
    for method, cells in data["returns"].items():
        r.setdefault(method, {}).update(cells)
COLS = args.terrains
for t in COLS:
    lib = json.loads((ROOT / "results" / "library" / "lib160" / f"{t}.json").read_text())
    r.setdefault(args.over, {})[t] = lib["returns"][args.over][t]
specialists = [f"{args.over}+{t}{args.suffix}" for t in LEVEL if f"{args.over}+{t}{args.suffix}" in r]
n = len(r[args.over][COLS[0]]["returns"])
print(f"{n} held-out episodes a cell (fields 100000-100039, reset seeds 30000+), paired with {args.over} "
      f"(results/library/lib160/)\n")
print(f"| method | " + " | ".join(COLS) + " |\n|---|" + "---|" * len(COLS))
print(f"| {args.over} | " + " | ".join(f"{r[args.over][t]['mean']:.1f} ± {r[args.over][t]['sem']:.1f}" for t in COLS) + " |")
for s in specialists:
    cells = []
    for t in COLS:
        d = paired(r[s][t]["returns"], r[args.over][t]["returns"])
        cells.append(f"{r[s][t]['mean']:.1f} ({d['diff']:+.1f} ± {d['sem']:.1f}, z {d['z']:.1f})")
    print(f"| {s} | " + " | ".join(cells) + " |")
rows, held = [], 0
for t in LEVEL:
    own = f"{args.over}+{t}{args.suffix}"
    if own not in r or t not in r[own]:
        continue
    other = max((s for s in specialists if s != own), key=lambda s: r[s][t]["mean"])
    d = paired(r[own][t]["returns"], r[other][t]["returns"])
    verdict = "holds" if d["z"] >= 2 else "level" if d["z"] > -2 else "fails"
    held += verdict == "holds"
    rows.append(f"| {t} | {own} ({r[own][t]['mean']:.1f}) | {other} ({r[other][t]['mean']:.1f}) | "
                f"{d['diff']:+.1f} ± {d['sem']:.1f} (z {d['z']:.1f}) | {verdict} |")
if rows:
    print("\n| terrain | its specialist | best other specialist | paired difference | diagonal |\n|---|---|---|---|---|")
    print("\n".join(rows))
    print(f"\nAmong the specialists, the diagonal holds on {held} of {len(rows)} level terrains.")
