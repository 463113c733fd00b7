#!/usr/bin/env python3
"""The main job. On a fresh clone it bootstraps .venv, the pinned requirements and the colcon
workspace (with progress shown), then runs COBRA on the default world.

Until the ROS 2 stack lands (issue 3), "the stack" is the simulation demo: a scripted gait
on the default terrain, written to out/sim_demo/ as a PNG (path + tactile image) and an MP4.
Arguments are passed to scripts/sim_demo.py (see --help).
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _bootstrap import bootstrap  # noqa: E402

if __name__ == "__main__":
    bootstrap()
    import sim_demo
    sys.exit(sim_demo.main(sys.argv[1:]))
