#!/usr/bin/env python3
"""The fine-tunes of residual_T6 (session 43) against the library on the same 160 held-out
episodes a cell (fields 100000-100039, reset seeds 30000-30159): each run's held-out cells
(heldout_*.json here, evaluate.py generalization --policy M1=RUN/policy ... --json) paired with
../../library/lib160/'s cells of the same terrain.
Run: .venv/bin/python results/residual_gaits/from_T6/compare.py"""

import json
from pathlib import Path

from cobra_local_nav.learning.episodes import paired

HERE = Path(__file__).resolve().parent
LIB160 = HERE.parents[1] / "library" / "lib160"
# file -> the gait it holds (evaluated under the name M1) and the terrain it trained on
RUNS = {"heldout_T1_160.json": ("T1 fine-tune", "T1"), "cross_T1_160.json": ("T1 fine-tune", "T1"),
        "heldout_T4_160.json": ("T4 fine-tune", "T4"), "heldout_T2_160.json": ("T2 fine-tune", "T2")}

print("| gait | trained on | held-out terrain | its return | residual_T6 | - residual_T6 | z | "
      "the terrain's own library gait | - it | z |\n|---|---|---|---|---|---|---|---|---|---|")
for name, (gait, trained) in RUNS.items():
    data = json.loads((HERE / name).read_text())
    assert data["seeds"] == [30000, 30159] and data["terrain_seeds"] == [100000, 100039], name
    for terrain, cell in data["returns"]["M1"].items():
        lib = json.loads((LIB160 / f"{terrain}.json").read_text())
        assert lib["episodes"] == data["episodes"], (name, terrain)
        lib = lib["returns"]
        own = {"T1": "residual_T1", "T2": "residual_T2", "T3": "sidewave_T3", "T4": "residual_T4",
               "T5": "wave_T5", "T6": "residual_T6"}[terrain]
        d = paired(cell["returns"], lib["residual_T6"][terrain]["returns"])
        e = paired(cell["returns"], lib[own][terrain]["returns"])
        print(f"| {gait} | {trained} | {terrain} | {cell['mean']:.1f} | {lib['residual_T6'][terrain]['mean']:.1f} | "
              f"{d['diff']:+.1f} ± {d['sem']:.1f} | {d['z']:.1f} | {own} ({lib[own][terrain]['mean']:.1f}) | "
              f"{e['diff']:+.1f} ± {e['sem']:.1f} | {e['z']:.1f} |")
