"""Does a gait run as well inside the Adaptors' library as on its own? Each gait of the new
library alone inside CobraAdaptive-v0 (oracle.OneGait: every joint on it, as the premise runs
it), against the same gait as its own policy in its training env (Table 1's cells in
results/evaluation.json), on the same 40 held-out episodes of T1-T6 (fields 100000-100039,
reset seeds 30000-30039). Session 36 saw the residual sidewinders score +3.4 ± 1.3 more on
their own on T7 and T8 (results/terrain_design/t7t8_patchwork/t7t8.txt).

    .venv/bin/python results/library/inside_library/inside.py run > inside_T1T6.json   # 10 min on one core
    .venv/bin/python results/library/inside_library/inside.py                            # the table
"""
import json
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
REPORT = HERE.parents[1] / "evaluation.json"
TERRAINS = ["T1", "T2", "T3", "T4", "T5", "T6"]


def run() -> None:
    from cobra_bringup.evaluation.patches import patch_cell
    from cobra_local_nav.learning.episodes import episode_pairs, summary
    from cobra_local_nav.library import NEXT_LIBRARY
    seeds = episode_pairs(30000, 40, (100000, 100039))
    out = {}
    for g in NEXT_LIBRARY:
        for t in TERRAINS:
            _, _, returns = patch_cell((g, t, seeds, tuple(NEXT_LIBRARY)))
            out.setdefault(g, {})[t] = summary(returns)
            print(f"{g} on {t}: {np.mean(returns):.1f}", file=sys.stderr, flush=True)
    print(json.dumps({"returns": out, "library": list(NEXT_LIBRARY), "episodes": seeds}, indent=1))


def table() -> None:
    from cobra_local_nav.learning.episodes import paired
    inside = json.loads((HERE / "inside_T1T6.json").read_text())
    report = json.loads(REPORT.read_text())["generalization"]
    if report["seeds"] != [30000, 30039] or report["terrain_seeds"] != [100000, 100039]:
        raise SystemExit("results/evaluation.json ran other episodes")
    print("| gait | " + " | ".join(TERRAINS) + " | pooled | z |\n|---" * 1 + "|---" * (len(TERRAINS) + 2) + "|")
    every_a, every_b = [], []
    for g in inside["library"]:
        cells, a_all, b_all = [], [], []
        for t in TERRAINS:
            a, b = report["returns"][g][t]["returns"], inside["returns"][g][t]["returns"]
            d = paired(a, b)
            cells.append(f"{d['diff']:+.1f} ± {d['sem']:.1f}")
            a_all += a
            b_all += b
        d = paired(a_all, b_all)
        every_a += a_all
        every_b += b_all
        print(f"| {g} | " + " | ".join(cells) + f" | {d['diff']:+.1f} ± {d['sem']:.1f} | {d['z']:.1f} |")
    d = paired(every_a, every_b)
    print(f"\nown policy - inside the library, every gait and terrain: {d['diff']:+.1f} ± {d['sem']:.1f} (z {d['z']:.1f}), "
          f"own / inside {np.mean(every_a) / np.mean(every_b):.3f}")


if __name__ == "__main__":
    run() if sys.argv[1:] == ["run"] else table()
