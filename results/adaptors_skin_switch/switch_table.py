"""A skin switch (skin_switch or skin_joint_switch) against the tilt switch, the best single gait of the library and the per-patch
oracle, on the same held-out episodes, pooled over the sets given (each SWITCH_JSON:PREMISE:TILT:
switch_40.py's file of the switch, the premise file of those episodes with the gaits and the
oracle, and the tilt switch on them); differences paired, ± their standard error, z = diff / SE:

    .venv/bin/python results/adaptors_skin_switch/switch_table.py SWITCH_JSON:PREMISE:TILT ...
"""
import json
import sys
from pathlib import Path

import numpy as np

from cobra_local_nav.learning.episodes import paired

cells: dict = {}
for spec in sys.argv[1:]:
    skin, premise, tilt = (json.loads(Path(p).read_text()) for p in spec.split(":"))
    if not skin["episodes"] == premise["episodes"] == tilt["episodes"]:
        raise SystemExit(f"{spec}: the files ran different episodes: no paired comparison")
    for t, cell in next(iter(skin["returns"].values())).items():          # the file's one switch
        got = cells.setdefault(t, {"skin": [], "tilt": [], "oracle": [], "singles": {}})
        got["skin"] += cell["returns"]
        got["tilt"] += tilt["returns"]["tilt_switch"][t]["returns"]
        got["oracle"] += premise["returns"]["oracle"][t]["returns"]
        for g in premise["library"]:
            got["singles"].setdefault(g, []).extend(premise["returns"][g][t]["returns"])
print("| terrain | skin switch | tilt switch | - tilt | z | best single gait | - best single | z | / best single "
      "| oracle | - oracle | z | / oracle | episodes |")
print("|---" * 14 + "|")
for t, got in sorted(cells.items()):
    skin, tilt, oracle = (np.asarray(got[k], float) for k in ("skin", "tilt", "oracle"))
    singles = {g: np.asarray(r, float) for g, r in got["singles"].items()}
    best = max(singles, key=lambda g: singles[g].mean())
    dt, ds, do = paired(skin, tilt), paired(skin, singles[best]), paired(skin, oracle)
    print(f"| {t} | {skin.mean():.1f} | {tilt.mean():.1f} | {dt['diff']:+.1f} ± {dt['sem']:.1f} | {dt['z']:.1f} "
          f"| {best} ({singles[best].mean():.1f}) | {ds['diff']:+.1f} ± {ds['sem']:.1f} | {ds['z']:.1f} "
          f"| {skin.mean() / singles[best].mean():.2f} | {oracle.mean():.1f} | {do['diff']:+.1f} ± {do['sem']:.1f} "
          f"| {do['z']:.1f} | {skin.mean() / oracle.mean():.2f} | {len(skin)} |")
