#!/usr/bin/env python3
"""Can the skin tell the ground apart? A classifier's held-out accuracy, from the taxels one
Adaptor reads (its joint's two links), at naming the curriculum terrain under that joint, beside
the majority class, the whole skin and the robot state (cobra_bringup.evaluation.touch_probe).

    python3 scripts/touch_probe.py                               # P1..P6, 12000 + 3000 steps
    COBRA_WORLDS=draft.yaml python3 scripts/touch_probe.py --terrains P1 P2 --json > probe.json

The steps are driven by whole-body gaits drawn whatever the ground (--drive library) or by the
per-joint patch oracle (--drive oracle), with per-joint noise; the training steps run on the
terrain_train fields, the held-out ones on terrain_eval (worlds.yaml seeds).
"""

from __future__ import annotations

import argparse
import json
import sys
import time

from _bootstrap import bootstrap


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--terrains", nargs="+", help="default: the phase-2 terrains (adaptation_terrains)")
    p.add_argument("--library", nargs="+", metavar="GAIT",
                   help="one gait per curriculum terrain (default: cobra_local_nav.library.NEXT_LIBRARY)")
    p.add_argument("--steps", type=int, default=12_000, help="training steps (0.5 s policy steps)")
    p.add_argument("--val-steps", type=int, default=3_000, help="held-out steps")
    p.add_argument("--epochs", type=int, default=15)
    p.add_argument("--drive", choices=["library", "oracle"], default="library",
                   help="library: the whole body on one uniformly drawn gait at a time, held 5 s, whatever the "
                   "ground; oracle: each joint on the gait of the terrain under it")
    p.add_argument("--noise", type=float, default=0.1, help="each joint's chance of a uniform gait a step")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--json", action="store_true")
    args = p.parse_args(argv)
    if not (10 <= args.steps <= 10**6 and 10 <= args.val_steps <= 10**6 and 1 <= args.epochs <= 1000
            and 0.0 <= args.noise <= 1.0 and 1 <= args.workers <= 64 and args.seed >= 0):
        p.error("--steps and --val-steps in 10..1e6, --epochs in 1..1000, --noise in [0, 1], --workers in 1..64, --seed >= 0")
    bootstrap()
    from cobra_bringup.evaluation.touch_probe import probe_table, run
    from cobra_local_nav.library import NEXT_LIBRARY, policies_dir
    from cobra_sim.worlds import adaptation_terrain_names, seed_range, terrain_names
    library = args.library or list(NEXT_LIBRARY)
    missing = [g for g in library if not (policies_dir() / g / "manifest.json").is_file()]
    known = adaptation_terrain_names() + terrain_names()
    terrains = args.terrains or adaptation_terrain_names()
    bad = [t for t in terrains if t not in known]
    if missing or bad:
        p.error(f"--library gaits must be shipped (not: {missing}); --terrains among {known} (not: {bad})")
    t0 = time.monotonic()
    print(f"touch probe: {args.steps} + {args.val_steps} steps on {' '.join(terrains)}, {args.workers} processes",
          file=sys.stderr)
    out = run(terrains, library, args.steps, args.val_steps, seed_range("terrain_train"), seed_range("terrain_eval"),
              args.epochs, args.noise, args.workers, args.seed, args.drive)
    out["wall_s"] = round(time.monotonic() - t0, 1)
    if args.json:
        print(json.dumps({k: v for k, v in out.items()}, indent=1, default=_plain))
    else:
        print(probe_table(out))
    return 0


def _plain(o):
    import numpy as np
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, np.generic):
        return o.item()
    raise TypeError(type(o).__name__)


if __name__ == "__main__":
    sys.exit(main())
