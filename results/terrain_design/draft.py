#!/usr/bin/env python3
"""Write a draft worlds.yaml: the package's worlds.yaml with candidate terrains added under
``terrains:``, for COBRA_WORLDS (docs/evaluation_protocol.md); with ``--replace``, candidates named
after a curriculum terrain take its place (a candidate then meets that terrain's fields). Usage:

    .venv/bin/python results/terrain_design/draft.py results/terrain_design/draft1_candidates.yaml out/draft1.yaml
    COBRA_WORLDS=out/draft1.yaml python3 scripts/evaluate.py generalization --methods scripted_sidewinding \\
        scripted_lateral_rolling scripted_helical_rolling scripted_tumbling --terrains C1 C2 C3 C4 C5 C6 \\
        --episodes 20 --workers 1 --winners
"""

import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2]
replace = "--replace" in sys.argv[1:]
argv = [a for a in sys.argv if a != "--replace"]
if len(argv) != 3:
    sys.exit(__doc__)
worlds = yaml.safe_load((ROOT / "ros_ws/src/cobra_sim/config/worlds.yaml").read_text())
extra = yaml.safe_load(Path(argv[1]).read_text())["terrains"]
clash = set(extra) & (set(worlds["terrains"]) | set(worlds.get("adaptation_terrains", {})))
if clash and not (replace and clash <= set(worlds["terrains"])):
    sys.exit(f"candidates {sorted(clash)} clash with terrains of worlds.yaml (--replace: curriculum names only)")
worlds["terrains"].update(extra)           # a replaced terrain keeps its place, so its fields
Path(argv[2]).parent.mkdir(parents=True, exist_ok=True)
Path(argv[2]).write_text(yaml.safe_dump(worlds, sort_keys=False))
print(f"wrote {argv[2]}: worlds.yaml {'with' if clash else '+'} {', '.join(extra)}")
