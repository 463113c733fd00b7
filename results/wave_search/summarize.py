#!/usr/bin/env python3
"""The paired tables of README.md beside this file: each CMA-ES wave on its terrain's held-out
episodes (fields 100000-100039 each twice, reset seeds 30000-30079), against the gaits run on
the same episodes (in the same file, or FILE:method in another one of the same episodes), on all 80 episodes, the first 40 (the protocol's cell) and
the next 40. Run: .venv/bin/python results/wave_search/summarize.py"""

import json
from pathlib import Path

from cobra_local_nav.learning.episodes import paired

HERE = Path(__file__).resolve().parent
TABLES = [("heldout_T6_80.json", "T6", "cma_T6", ["scripted_tumbling"]),
          ("heldout_T3_80.json", "T3", "cma_T3", ["scripted_lateral_rolling"]),
          ("heldout_T3_cont_80.json", "T3", "cma_T3c", ["scripted_lateral_rolling", "cma_T3"]),
          ("heldout_T3_cont2_80.json", "T3", "cma_T3c2",
           ["scripted_lateral_rolling", "heldout_T3_cont_80.json:cma_T3c"]),
          ("heldout_T5_80.json", "T5", "cma_T5", ["scripted_lateral_rolling", "residual_T1"])]


def cell(data, method, terrain):
    return data["returns"][method][terrain]


first = json.loads((HERE / "heldout_T3_80.json").read_text())
again = json.loads((HERE / "heldout_T3_cont_80.json").read_text())
assert cell(first, "cma_T3", "T3")["returns"] == cell(again, "cma_T3", "T3")["returns"], "T3's first wave moved"
for name, terrain, wave, others in TABLES:
    data = json.loads((HERE / name).read_text())
    assert data["terrain_seeds"] == [100000, 100039] and data["seeds"] == [30000, 30079], name
    mine = cell(data, wave, terrain)
    print(f"\n{name}: {wave} on {terrain}: {mine['mean']:.1f} ± {mine['sem']:.1f} ({mine['n']} episodes)")
    print("| against | its return | ratio | paired difference (80) | first 40 | next 40 |\n|---|---|---|---|---|---|")
    for other in others:
        source = data
        if ":" in other:
            name_other, other = other.split(":")
            source = json.loads((HERE / name_other).read_text())
            assert source["terrain_seeds"] == data["terrain_seeds"] and source["seeds"] == data["seeds"], name_other
        theirs = cell(source, other, terrain)
        a, b = mine["returns"], theirs["returns"]
        d, d1, d2 = paired(a, b), paired(a[:40], b[:40]), paired(a[40:], b[40:])
        print(f"| {other} | {theirs['mean']:.1f} ± {theirs['sem']:.1f} | {d['ratio']:.2f} | {d['diff']:+.1f} ± "
              f"{d['sem']:.1f} (z {d['z']:.1f}) | z {d1['z']:.1f} | z {d2['z']:.1f} |")
