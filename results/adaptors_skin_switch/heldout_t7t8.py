"""C2 on the held-out mixtures T7 and T8: a policy's evaluate.py generalization --json file against
the library's gaits (results/library/heldout_library_T7T8_40.json) and the retrained DR
(results/baselines_heldout/heldout_dr_tac_40.json), paired on the same (field, reset seed)
episodes; C2 asks 1.3x DR and 1.2x the best library gait:

    .venv/bin/python results/adaptors_skin_switch/heldout_t7t8.py METHOD RESULT_JSON
"""
import json
import sys
from pathlib import Path

import numpy as np

from cobra_local_nav.learning.episodes import paired

ROOT = Path(__file__).resolve().parents[1]
method, path = sys.argv[1], Path(sys.argv[2])
got = json.loads(path.read_text())
library = json.loads((ROOT / "library/heldout_library_T7T8_40.json").read_text())
dr = json.loads((ROOT / "baselines_heldout/heldout_dr_tac_40.json").read_text())
n = len(got["episodes"])
if got["episodes"] != library["episodes"][:n] or got["episodes"] != dr["episodes"][:n]:
    raise SystemExit("the files ran different episodes: no paired comparison")
print(f"| terrain | {method} | DR | / DR | z | best library gait | / best | - best | z |")
print("|---" * 9 + "|")
for t, cell in sorted(got["returns"][method].items()):
    a = np.asarray(cell["returns"], float)
    d = np.asarray(dr["returns"]["dr"][t]["returns"][:n], float)
    gaits = {g: np.asarray(r[t]["returns"][:n], float) for g, r in library["returns"].items()}
    best = max(gaits, key=lambda g: gaits[g].mean())
    vd, vb = paired(a, d), paired(a, gaits[best])
    print(f"| {t} | {a.mean():.1f} ± {a.std(ddof=1) / np.sqrt(n):.1f} | {d.mean():.1f} | {a.mean() / d.mean():.2f} | "
          f"{vd['z']:.1f} | {best} ({gaits[best].mean():.1f}) | {a.mean() / gaits[best].mean():.2f} | "
          f"{vb['diff']:+.1f} ± {vb['sem']:.1f} | {vb['z']:.1f} |")
