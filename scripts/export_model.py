#!/usr/bin/env python3
"""Write the COBRA model (built with mujoco.MjSpec from cobra_common/config/robot.yaml) as an MJCF file.

    python3 scripts/export_model.py --out cobra.xml                       # robot on terrain T1
    python3 scripts/export_model.py --out t5.xml --terrain T5 --terrain-seed 3
    python3 scripts/export_model.py --out cave.xml --world cave --cave-seed 2
    python3 scripts/export_model.py --out touch.xml --touch-reference      # + 207 <touch> sites
    python3 scripts/export_model.py --out cave.xml --world cave --map cave0.yaml  # + block map

Stock MuJoCo loads the file: mujoco.MjModel.from_xml_path(PATH), or
``python -m mujoco.viewer --mjcf PATH`` on a machine with a display.
The heightfield is written inline, so the file stands alone (a cave is ~15 MB).
``--map`` also writes a cave's 4 m block grid in the ROS map_server format (YAML + PGM; black
cells are walls), as the planner sees it.
"""

import argparse
import sys
from pathlib import Path

from _bootstrap import bootstrap


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", required=True, type=Path, help="MJCF file to write")
    parser.add_argument("--world", choices=["terrain", "cave"], default="terrain")
    parser.add_argument("--terrain", default="T1", help="terrain preset T1..T8 (world=terrain)")
    parser.add_argument("--terrain-seed", type=int, default=0)
    parser.add_argument("--cave-seed", type=int, default=0)
    parser.add_argument("--robot", type=Path, default=None, help="robot YAML (default: cobra_common's config/robot.yaml, the model's)")
    parser.add_argument("--touch-reference", action="store_true", help="add one <touch> site sensor per taxel")
    parser.add_argument("--map", type=Path, default=None, help="(caves) also write the block grid as map_server YAML + PGM")
    args = parser.parse_args()
    if args.map is not None and args.world != "cave":
        parser.error("--map: only a cave has a block grid (add --world cave)")
    bootstrap()

    import mujoco
    from cobra_sim.model import build_model
    from cobra_sim.params import ParamError, load_robot_params
    from cobra_sim.worlds import make_world

    try:
        params = load_robot_params(args.robot)
        world = make_world(args.world, args.terrain, args.terrain_seed if args.world == "terrain" else args.cave_seed)
    except ParamError as exc:
        parser.error(str(exc))
    model, _, spec = build_model(params, world, touch_reference=args.touch_reference)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(spec.to_xml())
    check = mujoco.MjModel.from_xml_path(str(args.out))
    print(f"wrote {args.out} ({args.out.stat().st_size / 1e6:.1f} MB): {check.nbody - 1} bodies, "
          f"{check.njnt} joints, {check.nu} actuators, {check.nsensor} sensors; "
          f"world {world.name}, {world.heights.shape[1]}x{world.heights.shape[0]} heightfield")
    if args.map is not None:
        grid = world.traversability_grid()
        write_map(args.map, grid)
        print(f"wrote {args.map} and {args.map.with_suffix('.pgm')}: the /map traversability grid, "
              f"{grid['width']}x{grid['height']} cells of {grid['resolution']} m")
    return 0


def write_map(path: Path, grid: dict) -> None:
    """map_server format: a binary PGM (top row = highest y) and its YAML description, in
    ``scale`` mode: pixel 255 (free) .. 0 (lethal) for cost 0..100, 205 for unknown."""
    import numpy as np
    cells = np.asarray(grid["data"], dtype=int).reshape(grid["height"], grid["width"])
    image = np.where(cells < 0, 205, np.round(255 * (1 - cells / 100))).astype(np.uint8)[::-1]
    pgm = path.with_suffix(".pgm")
    path.parent.mkdir(parents=True, exist_ok=True)
    pgm.write_bytes(f"P5\n{grid['width']} {grid['height']}\n255\n".encode() + image.tobytes())
    path.write_text(f"image: {pgm.name}\nmode: scale\nresolution: {grid['resolution']}\n"
                    f"origin: [{grid['origin'][0]}, {grid['origin'][1]}, 0.0]\nnegate: 0\n"
                    "occupied_thresh: 0.99\nfree_thresh: 0.0\n")


if __name__ == "__main__":
    sys.exit(main())
