"""Pair B (sidewave_T3 on descents, residual_T6 on the level) on draft 2's 40 held-out episodes a P:
the library with sidewave_T3 as M3, its per-patch oracle, the whole-skin switch and the per-joint
switch at 17 degrees (phase shared and independent), beside the singles of premise_40.json and
the earlier files on the same episodes. Run: .venv/bin/python results/adaptors_compatible/pairB/table.py"""
import json
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
W = str(HERE.parent.parent) + "/"
def load(path, method=None):
    d = json.load(open(path))["returns"]
    m = method or next(iter(d))
    return {t: np.array(v["returns"]) for t, v in d[m].items()}
P = [f"P{i}" for i in range(1, 7)]
prem = json.load(open(W + "terrain_design/patchwork/premise_40.json"))["returns"]
cells = {g: {t: np.array(prem[g][t]["returns"]) for t in P} for g in prem}
cells["sidewave_T3"] = load(W + "adaptors_compatible/single_sidelag_T3_from_T6_40.json")
cells["sidelag_T6"] = load(W + "adaptors_compatible/single_sidelag_T6_40.json")
cells["old_skin_switch"] = load(W + "adaptors_skin_switch/skin_switch_40.json")
D = str(HERE) + "/"
for name, f in [("oracle_v2", "oracle_v2.json"), ("skin_B", "skin_B.json"), ("joint_B_shared", "joint_B_t17_shared.json"), ("joint_B_indep", "joint_B_t17_indep.json")]:
    cells[name] = load(D + f)
LIB = ["residual_T1", "residual_T2", "sidewave_T3", "residual_T4", "wave_T5", "residual_T6"]
print("| run | " + " | ".join(P) + " | pooled |")
print("|---" * (len(P) + 2) + "|")
for m in LIB + ["oracle", "oracle_v2", "old_skin_switch", "skin_B", "joint_B_shared", "joint_B_indep", "sidelag_T6"]:
    print(f"| {m} | " + " | ".join(f"{cells[m][t].mean():.1f}" for t in P) + f" | {np.concatenate([cells[m][t] for t in P]).mean():.1f} |")
def pd(a, b):
    d = a - b; return d.mean(), d.std(ddof=1) / np.sqrt(len(d))
for m in ["skin_B", "joint_B_shared", "joint_B_indep"]:
    row = []
    for t in P:
        best = max(LIB, key=lambda g: cells[g][t].mean())
        dm, se = pd(cells[m][t], cells[best][t]); do, so = pd(cells[m][t], cells["oracle_v2"][t])
        row.append(f"{t}: {cells[m][t].mean()/cells[best][t].mean():.2f}x {best} (z {dm/se:.1f}), {cells[m][t].mean()/cells['oracle_v2'][t].mean():.2f}x oracle (z {do/so:.1f})")
    print(m, "\n  " + "\n  ".join(row))
