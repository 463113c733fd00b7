"""A clone of the tilt switch on draft 2's P1-P6, on held-out episodes, beside its teacher (the
tilt switch on the same episodes), the best single gait of the library and the per-patch
oracle, and what touch is worth to it:

    .venv/bin/python results/adaptors_tilt_clone/summarize.py METHOD TOUCH_JSON [TOUCH_JSON:PREMISE:TEACHER ...]

METHOD: the method of the evaluate.py touch --json files (adaptive or sac). A bare TOUCH_JSON
ran premise_40.json's episodes, compared with teacher_40.json; TOUCH_JSON:PREMISE:TEACHER names
another set's files (e.g. the second 40 episodes: ../terrain_design/patchwork/premise_seeds30040.json
and teacher_seeds30040.json). TEACHER is any file of one method's returns on those episodes
(teacher_40.py's, or ../adaptors_skin_switch/switch_40.py's). With several sets their episodes are pooled. Differences are
paired (the same episodes), ± their standard error; z = difference / SE.
"""
import json
import sys
from pathlib import Path

import numpy as np

from cobra_local_nav.learning.episodes import paired

HERE = Path(__file__).parent
method, sets = sys.argv[1], sys.argv[2:]
cells: dict = {}
for spec in sets:
    touch_path, premise_path, teacher_path = (spec.split(":") if ":" in spec else
                                              (spec, HERE.parent / "terrain_design/patchwork/premise_40.json",
                                               HERE / "teacher_40.json"))
    touch, premise, teacher = (json.loads(Path(p).read_text()) for p in (touch_path, premise_path, teacher_path))
    if not touch["episodes"] == premise["episodes"] == teacher["episodes"]:
        raise SystemExit(f"{spec}: the files ran different episodes: no paired comparison")
    for t, cell in touch["touch"][method].items():
        got = cells.setdefault(t, {"as_is": [], "mean_touch": [], "teacher": [], "oracle": [], "singles": {}})
        got["as_is"] += cell["as_is"]
        got["mean_touch"] += cell["mean_touch"]
        got["teacher"] += next(iter(teacher["returns"].values()))[t]["returns"]     # the file's one method
        got["oracle"] += premise["returns"]["oracle"][t]["returns"]
        for g in premise["library"]:
            got["singles"].setdefault(g, []).extend(premise["returns"][g][t]["returns"])
print(f"| terrain | {method} | teacher | - teacher | z | best single gait | - best single | z | oracle | / oracle "
      "| mean touch | cost of losing touch | z | episodes |")
print("|---" * 14 + "|")
for t, got in sorted(cells.items()):
    a, mean_touch, tt, oracle = (np.asarray(got[k], float) for k in ("as_is", "mean_touch", "teacher", "oracle"))
    singles = {g: np.asarray(r, float) for g, r in got["singles"].items()}
    best = max(singles, key=lambda g: singles[g].mean())
    dt, ds, dm = paired(a, tt), paired(a, singles[best]), paired(a, mean_touch)
    print(f"| {t} | {a.mean():.1f} | {tt.mean():.1f} | {dt['diff']:+.1f} ± {dt['sem']:.1f} | {dt['z']:.1f} "
          f"| {best} ({singles[best].mean():.1f}) | {ds['diff']:+.1f} ± {ds['sem']:.1f} | {ds['z']:.1f} "
          f"| {oracle.mean():.1f} | {a.mean() / oracle.mean():.2f} | {mean_touch.mean():.1f} "
          f"| {100 * dm['diff'] / a.mean():.0f} % | {dm['z']:.1f} | {len(a)} |")
