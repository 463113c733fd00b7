"""A shipped Adaptor on P1-P6 at 80 paired held-out episodes a P (evaluate.py touch --json on reset
seeds 30000-30039 and on 30040-30079, the episodes of premise.py's two sets) against each P's
best single gait of the library and the per-patch oracle, and what touch is worth to it:

    .venv/bin/python results/adaptors_patch4/summary80.py FIRST_JSON SECOND_JSON METHOD

The P5 of these files is the P5 of before session 35 (descent_fraction 0.6, kept in
../adaptors_compatible/worlds_patch4.yaml); the P5 of worlds.yaml since: p5_040/p5.py.
"""
import json
import sys
from pathlib import Path

import numpy as np

from cobra_local_nav.learning.episodes import paired


def table(first: dict, second: dict, method: str, cells: dict, library, episodes) -> str:
    """The table of ``method`` (its two evaluate.py touch --json sets) against ``cells`` ({gait or
    'oracle': {P: summary with returns}}, the same ``episodes`` in the same order)."""
    if first["episodes"] + second["episodes"] != episodes:
        raise SystemExit("the touch files ran other episodes than the premise's: no paired comparison")
    lines = [f"| terrain | {method} | best single gait | - best single | z | / best single | oracle | - oracle | z "
             "| / oracle | mean touch | cost of losing touch | z |", "|---" * 13 + "|"]
    for t in sorted(first["touch"][method]):
        a = np.asarray(first["touch"][method][t]["as_is"] + second["touch"][method][t]["as_is"], float)
        m = np.asarray(first["touch"][method][t]["mean_touch"] + second["touch"][method][t]["mean_touch"], float)
        best = max(library, key=lambda g: cells[g][t]["mean"])
        b, o = np.asarray(cells[best][t]["returns"], float), np.asarray(cells["oracle"][t]["returns"], float)
        db, do, dm = paired(a, b), paired(a, o), paired(a, m)
        lines.append(f"| {t} | {a.mean():.1f} | {best} ({b.mean():.1f}) | {db['diff']:+.1f} ± {db['sem']:.1f} | "
                     f"{db['z']:.1f} | {a.mean() / b.mean():.2f} | {o.mean():.1f} | {do['diff']:+.1f} ± {do['sem']:.1f} "
                     f"| {do['z']:.1f} | {a.mean() / o.mean():.2f} | {m.mean():.1f} | {100 * dm['diff'] / a.mean():.0f} % "
                     f"| {dm['z']:.1f} |")
    return "\n".join(lines)


if __name__ == "__main__":
    from premise import pooled_cells
    first, second = (json.loads(Path(p).read_text()) for p in sys.argv[1:3])
    print(table(first, second, sys.argv[3], *pooled_cells()))
