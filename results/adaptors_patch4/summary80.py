"""A shipped Adaptor on P1-P6 at 80 paired held-out episodes a P (evaluate.py touch --json on reset
seeds 30000-30039 and on 30040-30079, the episodes of premise.py's two sets) against each P's
best single gait of the library and the per-patch oracle, and what touch is worth to it:

    .venv/bin/python results/adaptors_patch4/summary80.py FIRST_JSON SECOND_JSON METHOD
"""
import json
import sys
from pathlib import Path

import numpy as np

from cobra_local_nav.learning.episodes import paired
from premise import pooled_cells

first, second = (json.loads(Path(p).read_text()) for p in sys.argv[1:3])
method = sys.argv[3]
cells, library, episodes = pooled_cells()
if first["episodes"] + second["episodes"] != episodes:
    raise SystemExit("the touch files ran other episodes than the premise's: no paired comparison")
print(f"| terrain | {method} | best single gait | - best single | z | / best single | oracle | - oracle | z "
      "| / oracle | mean touch | cost of losing touch | z |")
print("|---" * 13 + "|")
for t in sorted(first["touch"][method]):
    a = np.asarray(first["touch"][method][t]["as_is"] + second["touch"][method][t]["as_is"], float)
    m = np.asarray(first["touch"][method][t]["mean_touch"] + second["touch"][method][t]["mean_touch"], float)
    best = max(library, key=lambda g: cells[g][t]["mean"])
    b, o = np.asarray(cells[best][t]["returns"], float), np.asarray(cells["oracle"][t]["returns"], float)
    db, do, dm = paired(a, b), paired(a, o), paired(a, m)
    print(f"| {t} | {a.mean():.1f} | {best} ({b.mean():.1f}) | {db['diff']:+.1f} ± {db['sem']:.1f} | {db['z']:.1f} "
          f"| {a.mean() / b.mean():.2f} | {o.mean():.1f} | {do['diff']:+.1f} ± {do['sem']:.1f} | {do['z']:.1f} "
          f"| {a.mean() / o.mean():.2f} | {m.mean():.1f} | {100 * dm['diff'] / a.mean():.0f} % | {dm['z']:.1f} |")
