#!/usr/bin/env python3
"""Run a scripted gait on a terrain or in a cave and draw what happened.

    python3 scripts/sim_demo.py                                   # sidewinding on T1, 20 s
    python3 scripts/sim_demo.py --gait lateral_rolling --terrain T5 --seconds 30
    python3 scripts/sim_demo.py --world cave --cave-seed 2 --gait sidewinding

Writes into --out (default out/sim_demo/):
- <name>.png: the top-down CoM path over the heightfield, and the tactile image (taxel id
  against time, force in N) of the whole skin;
- <name>.mp4: a video from a camera that follows the robot, where offscreen rendering works
  (MUJOCO_GL=egl, set here when no display is present); otherwise it says why not.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from _bootstrap import ROOT, bootstrap


def parse_args(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--world", choices=["terrain", "cave"], default="terrain")
    parser.add_argument("--terrain", default="T1", help="terrain preset T1..T8")
    parser.add_argument("--terrain-seed", type=int, default=0)
    parser.add_argument("--cave-seed", type=int, default=0)
    parser.add_argument("--gait", default="sidewinding",
                        help="sidewinding, lateral_rolling, helical_rolling or tumbling")
    parser.add_argument("--seconds", type=float, default=20.0, help="simulated time")
    parser.add_argument("--out", type=Path, default=ROOT / "out" / "sim_demo")
    parser.add_argument("--no-video", action="store_true", help="skip the MP4")
    args = parser.parse_args(argv)
    if not 0 < args.seconds <= 3600:
        parser.error("--seconds: expected a duration in (0, 3600]")
    return parser, args


def draw(path_png: Path, world, log: dict, layout, title: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    com, t, tactile = log["com"], log["time"], log["tactile"]
    fig, (ax_map, ax_tac) = plt.subplots(1, 2, figsize=(14, 5.5), gridspec_kw={"width_ratios": [1, 1.6]})
    # Top-down map: for a cave, a window around the path (the whole cave is 155 m wide).
    sx, sy = world.size
    x0, y0 = world.origin
    if world.blocks is not None:
        cx, cy = com[:, 0].mean(), com[:, 1].mean()
        span = max(8.0, np.ptp(com[:, 0]) + 4, np.ptp(com[:, 1]) + 4) / 2
        ax_map.set_xlim(cx - span, cx + span)
        ax_map.set_ylim(cy - span, cy + span)
    image = ax_map.imshow(world.heights, origin="lower", cmap="terrain",
                          extent=(x0, x0 + sx, y0, y0 + sy))
    fig.colorbar(image, ax=ax_map, label="height (m)", shrink=0.8)
    ax_map.plot(com[:, 0], com[:, 1], "r-", lw=1.5, label="CoM path")
    ax_map.plot(*com[0, :2], "wo", mec="k", label="start")
    ax_map.plot(*com[-1, :2], "r*", ms=12, mec="k", label="end")
    ax_map.set_xlabel("x (m)")
    ax_map.set_ylabel("y (m)")
    ax_map.set_title(f"{world.name}: {world.description}", fontsize=9)
    ax_map.legend(loc="upper right", fontsize=8)
    # Tactile image: rows are taxel ids (head at the top), columns are samples in time.
    tac = ax_tac.imshow(tactile.T, aspect="auto", origin="upper", cmap="magma",
                        extent=(t[0], t[-1], layout.n_taxels - 0.5, -0.5),
                        vmax=max(np.percentile(tactile, 99.5), 1e-6))
    fig.colorbar(tac, ax=ax_tac, label="normal force (N)")
    for ring_start in np.flatnonzero(np.diff(layout.link)) + 0.5:
        ax_tac.axhline(ring_start, color="w", lw=0.3, alpha=0.4)
    ax_tac.set_xlabel("time (s)")
    ax_tac.set_ylabel("taxel id (head -> tail; lines between links)")
    ax_tac.set_title("whole-body tactile image", fontsize=9)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path_png, dpi=110)
    plt.close(fig)


def main(argv=None) -> int:
    parser, args = parse_args(argv)
    bootstrap()
    if "MUJOCO_GL" not in os.environ and not os.environ.get("DISPLAY"):
        os.environ["MUJOCO_GL"] = "egl"          # headless offscreen rendering
    import numpy as np
    from cobra_local_nav.open_loop import GaitRunner, speed
    from cobra_sim.core import CobraSim
    from cobra_sim.params import ParamError
    from cobra_sim.worlds import make_world

    try:
        seed = args.terrain_seed if args.world == "terrain" else args.cave_seed
        world = make_world(args.world, args.terrain, seed)
        sim = CobraSim(world)
        runner = GaitRunner(sim, args.gait)
    except (ParamError, ValueError) as exc:
        parser.error(str(exc))
    name = f"{world.name}_seed{world.seed}_{args.gait}" if args.world == "terrain" else f"{world.name}_{args.gait}"
    args.out.mkdir(parents=True, exist_ok=True)
    print(f"running {args.gait} on {world.name} for {args.seconds:.0f} s ...", flush=True)

    frames, renderer, video_note = [], None, None
    if not args.no_video:
        try:
            from cobra_sim.env import make_renderer
            renderer = make_renderer(sim.model, 640, 480)
        except RuntimeError as exc:
            video_note = f"no MP4: {exc}"

    from cobra_sim.env import tracking_camera
    log = {"time": [], "com": [], "tactile": []}
    ticks = int(round(args.seconds / sim.control_dt))
    frame_every = int(round(1 / (25 * sim.control_dt)))     # 25 fps
    for k in range(ticks):
        runner.tick()
        if (k + 1) % 2 == 0:                                  # 50 Hz, the /tactile rate
            log["time"].append(sim.time)
            log["com"].append(sim.com())
            log["tactile"].append(sim.tactile())
        if renderer is not None and k % frame_every == 0:
            renderer.update_scene(sim.data, camera=tracking_camera(sim))
            frames.append(renderer.render().copy())
        if (k + 1) % max(1, ticks // 10) == 0:
            print(f"  {100 * (k + 1) // ticks:3d} %  t = {sim.time:6.1f} s", flush=True)
    log = {k: np.asarray(v) for k, v in log.items()}

    from cobra_local_nav.open_loop import GaitLog
    v = speed(GaitLog(time=list(log["time"]), com=list(log["com"])), skip=min(2.0, args.seconds / 4))
    png = args.out / f"{name}.png"
    draw(png, world, log, sim.layout, f"{args.gait} on {world.name}: {v:.2f} m/s "
         f"({v / sim.params.robot['length']:.2f} body lengths/s)")
    print(f"wrote {png}")
    if frames:
        try:
            import imageio.v2 as imageio
            mp4 = args.out / f"{name}.mp4"
            imageio.mimsave(mp4, frames, fps=25, macro_block_size=1)
            print(f"wrote {mp4} ({len(frames)} frames)")
        except Exception as exc:  # the encoder is optional at run time
            print(f"no MP4: could not encode video ({exc})")
    elif video_note:
        print(video_note)
    print(f"mean speed after start-up: {v:.3f} m/s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
