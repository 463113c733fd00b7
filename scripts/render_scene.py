#!/usr/bin/env python3
"""Draw the last frame of the live view's 3D scene from a bag of run_stack.py --record (PNG),
offscreen: what Foxglove shows (docs/seeing_the_robot.md).

    python3 scripts/render_scene.py out/runs/<run>/bag docs/figures/scene.png [--window 1.5] [--at SECONDS]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from _bootstrap import bootstrap


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("bag", type=Path, help="the bag folder of a run_stack.py --record run")
    p.add_argument("out", type=Path, help="the PNG to write")
    p.add_argument("--window", type=float, default=1.5, help="half-width (m) of the ground shown around the robot")
    p.add_argument("--at", type=float, default=None, metavar="SECONDS",
                   help="the frame at this sim time (default: the last)")
    args = p.parse_args(argv)
    if not args.window > 0:
        p.error("--window must be positive")
    bootstrap()
    from cobra_viz.render import render
    try:
        print(f"wrote {render(args.bag, args.out, args.window, args.at)}")
    except (FileNotFoundError, ValueError) as exc:
        p.error(str(exc))
    return 0


if __name__ == "__main__":
    sys.exit(main())
