"""A clone of the tilt switch on draft 2's P1-P6, on the 40 held-out episodes of
premise_40.json, beside its teacher (teacher_40.json: the tilt switch on the same episodes),
the best single gait of the library and the per-patch oracle, and what touch is worth to it:

    .venv/bin/python results/adaptors_tilt_clone/summarize.py TOUCH_JSON METHOD

TOUCH_JSON: evaluate.py touch --json's output; METHOD: its method (adaptive or sac).
Differences are paired (the same episodes), ± their standard error; z = difference / SE.
"""
import json
import sys
from pathlib import Path

import numpy as np

from cobra_local_nav.learning.episodes import paired

HERE = Path(__file__).parent
touch = json.loads(Path(sys.argv[1]).read_text())
method = sys.argv[2]
premise = json.loads((HERE.parent / "terrain_design/patchwork/premise_40.json").read_text())
teacher = json.loads((HERE / "teacher_40.json").read_text())
if not touch["episodes"] == premise["episodes"] == teacher["episodes"]:
    raise SystemExit("the files ran different episodes: no paired comparison")
print(f"| terrain | {method} | teacher | - teacher | z | best single gait | - best single | z | oracle | / oracle "
      "| mean touch | cost of losing touch | z |")
print("|---" * 13 + "|")
for t, cell in sorted(touch["touch"][method].items()):
    a, mean_touch = np.asarray(cell["as_is"], float), np.asarray(cell["mean_touch"], float)
    tt = np.asarray(teacher["returns"]["tilt_switch"][t]["returns"], float)
    singles = {g: np.asarray(premise["returns"][g][t]["returns"], float) for g in premise["library"]}
    best = max(singles, key=lambda g: singles[g].mean())
    oracle = np.asarray(premise["returns"]["oracle"][t]["returns"], float)
    dt, ds, dm = paired(a, tt), paired(a, singles[best]), paired(a, mean_touch)
    print(f"| {t} | {a.mean():.1f} | {tt.mean():.1f} | {dt['diff']:+.1f} ± {dt['sem']:.1f} | {dt['z']:.1f} "
          f"| {best} ({singles[best].mean():.1f}) | {ds['diff']:+.1f} ± {ds['sem']:.1f} | {ds['z']:.1f} "
          f"| {oracle.mean():.1f} | {a.mean() / oracle.mean():.2f} | {mean_touch.mean():.1f} "
          f"| {100 * dm['diff'] / a.mean():.0f} % | {dm['z']:.1f} |")
