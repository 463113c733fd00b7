"""An Adaptor policy on draft 2's P1-P6 beside each library gait alone and the per-patch oracle,
on the same 40 held-out episodes, and what touch is worth to it (README.txt):

    .venv/bin/python results/adaptors_next_ent/summarize.py [TOUCH_JSON [METHOD]]

TOUCH_JSON: evaluate.py touch --json's output (default: this run's touch_40.json); METHOD: its
method (default adaptive).
"""
import json
import sys
from pathlib import Path

import numpy as np

from cobra_local_nav.learning.episodes import paired

HERE = Path(__file__).parent
touch = json.loads(Path(sys.argv[1] if len(sys.argv) > 1 else HERE / "touch_40.json").read_text())
method = sys.argv[2] if len(sys.argv) > 2 else "adaptive"
premise = json.loads((HERE.parent / "terrain_design/patchwork/premise_40.json").read_text())
if touch["episodes"] != premise["episodes"]:
    raise SystemExit("the two files ran different episodes: no paired comparison")
dec = touch["touch"][method]
library = premise["library"]
print(f"| terrain | {method} | best single gait | / best single | paired difference | z | oracle | / oracle | z "
      "| mean touch | cost of losing touch | z |")
print("|---" * 13 + "|")
for t in sorted(dec):
    a = np.asarray(dec[t]["as_is"], float)
    singles = {g: np.asarray(premise["returns"][g][t]["returns"], float) for g in library}
    best = max(singles, key=lambda g: singles[g].mean())
    oracle = np.asarray(premise["returns"]["oracle"][t]["returns"], float)
    ds, do = paired(a, singles[best]), paired(a, oracle)
    dt = paired(a, np.asarray(dec[t]["mean_touch"], float))
    m = np.mean(dec[t]["mean_touch"])
    print(f"| {t} | {a.mean():.1f} | {best} ({singles[best].mean():.1f}) | {a.mean() / singles[best].mean():.2f} | "
          f"{ds['diff']:+.1f} ± {ds['sem']:.1f} | {ds['z']:.1f} | {oracle.mean():.1f} | {a.mean() / oracle.mean():.2f} | "
          f"{do['z']:.1f} | {m:.1f} | {100 * (1 - m / a.mean()):.0f} % | {dt['z']:.1f} |")
