#!/usr/bin/env python3
"""Write the COBRA model (built with mujoco.MjSpec from config/robot.yaml) as an MJCF file.

    python3 scripts/export_model.py --out cobra.xml                       # robot on terrain T1
    python3 scripts/export_model.py --out t5.xml --terrain T5 --terrain-seed 3
    python3 scripts/export_model.py --out cave.xml --world cave --cave-seed 2
    python3 scripts/export_model.py --out touch.xml --touch-reference      # + 207 <touch> sites

Stock MuJoCo loads the file: mujoco.MjModel.from_xml_path(PATH), or
``python -m mujoco.viewer --mjcf PATH`` on a machine with a display.
The heightfield is written inline, so the file stands alone (a cave is ~15 MB).
"""

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _bootstrap import bootstrap  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", required=True, type=Path, help="MJCF file to write")
    parser.add_argument("--world", choices=["terrain", "cave"], default="terrain")
    parser.add_argument("--terrain", default="T1", help="terrain preset T1..T8 (world=terrain)")
    parser.add_argument("--terrain-seed", type=int, default=0)
    parser.add_argument("--cave-seed", type=int, default=0)
    parser.add_argument("--robot", type=Path, default=None, help="robot YAML (default: cobra_sim's config/robot.yaml)")
    parser.add_argument("--touch-reference", action="store_true", help="add one <touch> site sensor per taxel")
    args = parser.parse_args()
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
    return 0


if __name__ == "__main__":
    sys.exit(main())
