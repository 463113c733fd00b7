#!/usr/bin/env python3
"""The tables of an evaluate.py patches JSON: each cell, each method's paired difference from
the whole-body oracle, and the premise per terrain (the best single gait over the better oracle).
Run: .venv/bin/python results/terrain_design/patchwork/summarize.py FILE.json"""
import json, sys
from cobra_bringup.evaluation.generalization import table, paired_table
from cobra_bringup.evaluation.patches import premise_table
r = json.load(open(sys.argv[1]))
lib, res = r["library"], r["returns"]
T = sorted({t for m in res.values() for t in m})
m = lib + ["oracle", "oracle_joint"]
print(table(res, m, T)); print(); print(paired_table(res, m, T, "oracle")); print(); print(premise_table(res, lib, T))
