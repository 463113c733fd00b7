"""Each gait of the new library alone on candidate terrain kinds, whole (not in patches), in the
Adaptors' env (CobraAdaptive-v0), on the held-out fields: which library gait wins on a kind, so
that a per-patch oracle knows what to run there. The cells are evaluation.patches.patch_cell's
(the library gaits, no oracle); the terrain file comes from COBRA_WORLDS.

    COBRA_WORLDS=results/terrain_design/touch_worlds/worlds_kinds.yaml \
        .venv/bin/python results/terrain_design/touch_worlds/scan_kinds.py B1 B2 --episodes 10 > scan.json
"""

import argparse
import json
import multiprocessing as mp
import sys
import time

if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("terrains", nargs="+")
    ap.add_argument("--episodes", type=int, default=10)
    ap.add_argument("--seeds", type=int, default=30000)
    ap.add_argument("--workers", type=int, default=1)
    args = ap.parse_args()
    import numpy as np
    from cobra_bringup.evaluation.generalization import paired_table, table
    from cobra_bringup.evaluation.patches import patch_cell
    from cobra_local_nav.learning.episodes import episode_pairs, summary
    from cobra_local_nav.library import LIBRARY_WAVE_T3
    from cobra_sim.worlds import seed_range
    library = list(LIBRARY_WAVE_T3)
    seeds = episode_pairs(args.seeds, args.episodes, seed_range("terrain_eval"))
    jobs = [(m, t, seeds, tuple(library)) for m in library for t in args.terrains]
    results, t0 = {}, time.monotonic()
    with mp.get_context("spawn").Pool(args.workers) as pool:
        for m, t, out in pool.imap_unordered(patch_cell, jobs):
            results.setdefault(m, {})[t] = summary(out)
            print(f"{m} on {t}: {np.mean(out):.1f} ({time.monotonic() - t0:.0f} s)", file=sys.stderr, flush=True)
    best = {t: max(library, key=lambda m: results[m][t]["mean"]) for t in args.terrains}
    print(table(results, library, args.terrains), file=sys.stderr)
    for t in args.terrains:
        print(paired_table(results, library, [t], best[t]), file=sys.stderr)
    print(json.dumps({"returns": results, "library": library, "episodes": seeds, "best": best}, indent=1))
