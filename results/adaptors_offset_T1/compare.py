#!/usr/bin/env python3
"""The trial's decSAC against the shipped one (`../adaptors_patch4/dec_reach1_B4/`) and each
against the best single gait of its own library, per P on the same 40 held-out episodes
(fields 100000-100039, reset seeds 30000-30039): the library gaits' cells of
`../adaptors_compatible/patch4_v2/` and `single_40.json` (residual_T6_offset_T1 alone).
Run: .venv/bin/python results/adaptors_offset_T1/compare.py"""
import json
from pathlib import Path

from cobra_local_nav.learning.episodes import paired

HERE = Path(__file__).resolve().parent
OLD = ["residual_T1", "residual_T2", "sidewave_T3", "residual_T4", "wave_T5", "residual_T6"]
NEW = ["residual_T6_offset_T1"] + OLD[1:]
PS = [f"P{i}" for i in range(1, 7)]
trial = json.loads((HERE / "dec" / "touch_40.json").read_text())
ship = json.loads((HERE.parent / "adaptors_patch4" / "dec_reach1_B4" / "touch_40.json").read_text())
single = json.loads((HERE / "single_40.json").read_text())
cells = {"residual_T6_offset_T1": single["returns"]["residual_T6_offset_T1"]}
for g in OLD + ["oracle"]:
    data = json.loads((HERE.parent / "adaptors_compatible" / "patch4_v2" / f"{g}.json").read_text())
    assert data["episodes"] == trial["episodes"], g
    (_, cells[g]), = data["returns"].items()
assert ship["episodes"] == trial["episodes"] == single["episodes"]
print("| P | trial decSAC | shipped decSAC | trial - shipped | trial / its best single gait (z) | "
      "shipped / its best single gait (z) | trial, mean touch |\n|---|---|---|---|---|---|---|")
pooled = {"trial": [], "ship": [], "mean": []}
for p in PS:
    y, x = trial["touch"]["adaptive"][p]["as_is"], ship["touch"]["adaptive"][p]["as_is"]
    m = trial["touch"]["adaptive"][p]["mean_touch"]
    pooled["trial"] += y
    pooled["ship"] += x
    pooled["mean"] += m
    bn, bo = (max(lib, key=lambda g: cells[g][p]["mean"]) for lib in (NEW, OLD))
    dn, do, d = paired(y, cells[bn][p]["returns"]), paired(x, cells[bo][p]["returns"]), paired(y, x)
    print(f"| {p} | {sum(y) / len(y):.1f} | {sum(x) / len(x):.1f} | {d['diff']:+.1f} ± {d['sem']:.1f} | "
          f"{dn['ratio']:.2f} over {bn} ({dn['z']:.1f}) | {do['ratio']:.2f} over {bo} ({do['z']:.1f}) | {sum(m) / len(m):.1f} |")
d = paired(pooled["trial"], pooled["ship"])
t = sum(pooled["trial"]) / len(pooled["trial"])
print(f"\npooled: trial {t:.1f}, shipped {sum(pooled['ship']) / len(pooled['ship']):.1f}, "
      f"{d['diff']:+.1f} ± {d['sem']:.1f} (z {d['z']:.1f}); the trial with mean touch "
      f"{sum(pooled['mean']) / len(pooled['mean']):.1f} ({1 - sum(pooled['mean']) / sum(pooled['trial']):.0%} lost)")
