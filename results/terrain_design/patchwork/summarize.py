#!/usr/bin/env python3
"""The tables of one or more evaluate.py patches JSONs (several: their episodes pooled per cell,
e.g. the same fields with reset seeds 30000.. and 30040..): each cell, each method's paired
difference from the whole-body oracle, and the premise per terrain (the best single gait over
the better oracle).
Run: .venv/bin/python results/terrain_design/patchwork/summarize.py FILE.json [MORE.json ...]"""
import json, sys
from cobra_bringup.evaluation.generalization import table, paired_table
from cobra_bringup.evaluation.patches import premise_table
from cobra_local_nav.learning.episodes import summary
runs = [json.load(open(f)) for f in sys.argv[1:]]
lib = runs[0]["library"]
assert all(r["library"] == lib for r in runs), "the files must run the same library"
episodes = [tuple(e) for r in runs for e in r["episodes"]]
assert len(set(episodes)) == len(episodes), "the files must not repeat an episode"
res = {m: {t: summary([x for r in runs for x in r["returns"][m][t]["returns"]]) for t in runs[0]["returns"][m]}
       for m in runs[0]["returns"]}
T = sorted({t for m in res.values() for t in m})
m = lib + ["oracle", "oracle_joint"]
print(f"{len(episodes)} episodes a cell")
print(table(res, m, T)); print(); print(paired_table(res, m, T, "oracle")); print(); print(premise_table(res, lib, T))
