"""An Adaptor on P1-P6 (evaluate.py touch --json, the 40 held-out episodes of
../adaptors_compatible/patch4_v2/) beside its teacher, the best single gait of the library and
the per-patch oracle (patch4_v2's files on the same episodes), and what touch is worth to it
(the same episodes with the taxel history and the links' forces at their means):

    .venv/bin/python results/adaptors_patch4/summary.py TOUCH_JSON:METHOD TEACHER_STEM

TEACHER_STEM: the stem of a patch4_v2 file (e.g. joint_B_t17_reach1, skin_B). Differences are
paired (± standard error, z); the last row pools the six P, against each P's own best single gait.
"""
import json
import sys
from pathlib import Path

import numpy as np

from cobra_local_nav.library import NEXT_LIBRARY
from cobra_local_nav.learning.episodes import paired
from premise import first_set


def cells(stem: str) -> tuple[dict, list]:
    returns, episodes, _ = first_set(stem)
    return {t: np.asarray(r, float) for t, r in returns.items()}, episodes


spec, teacher_stem = sys.argv[1], sys.argv[2]
path, method = spec.rsplit(":", 1)
touch = json.loads(Path(path).read_text())
teacher, episodes = cells(teacher_stem)
oracle, _ = cells("oracle")
singles = {g: cells(g)[0] for g in NEXT_LIBRARY}
if touch["episodes"] != episodes or any(cells(g)[1] != episodes for g in NEXT_LIBRARY):
    raise SystemExit("the files ran different episodes: no paired comparison")
print(f"| terrain | {method} | teacher | - teacher | z | best single gait | - best single | z | / best single "
      "| oracle | / oracle | mean touch | cost of losing touch | z |")
print("|---" * 14 + "|")
pool = {k: [] for k in ("a", "m", "tt", "best", "o")}
for t in sorted(touch["touch"][method]):
    a = np.asarray(touch["touch"][method][t]["as_is"], float)
    m = np.asarray(touch["touch"][method][t]["mean_touch"], float)
    best = max(NEXT_LIBRARY, key=lambda g: singles[g][t].mean())
    for k, v in (("a", a), ("m", m), ("tt", teacher[t]), ("best", singles[best][t]), ("o", oracle[t])):
        pool[k].append(v)
    rows = [(t, a, m, teacher[t], singles[best][t], oracle[t], f"{best} ({singles[best][t].mean():.1f})")]
    if t == sorted(touch["touch"][method])[-1]:
        joined = {k: np.concatenate(v) for k, v in pool.items()}
        rows.append((f"pooled ({len(joined['a'])})", joined["a"], joined["m"], joined["tt"], joined["best"],
                     joined["o"], f"each P's ({joined['best'].mean():.1f})"))
    for name, a, m, tt, b, o, label in rows:
        dt, db, dm = paired(a, tt), paired(a, b), paired(a, m)
        print(f"| {name} | {a.mean():.1f} | {tt.mean():.1f} | {dt['diff']:+.1f} ± {dt['sem']:.1f} | {dt['z']:.1f} "
              f"| {label} | {db['diff']:+.1f} ± {db['sem']:.1f} | {db['z']:.1f} | {a.mean() / b.mean():.2f} "
              f"| {o.mean():.1f} | {a.mean() / o.mean():.2f} | {m.mean():.1f} | {100 * dm['diff'] / a.mean():.0f} % "
              f"| {dm['z']:.1f} |")
