"""The live view's scene drawn offscreen (matplotlib) from a bag that run_stack.py --record
wrote: the picture in README.md of what Foxglove shows. Reads the MCAP file with the stock
``mcap`` reader and decodes the scene as the live view sends it (cobra_viz.schemas).

    python3 scripts/render_scene.py out/runs/<run>/bag docs/figures/scene.png
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from cobra_viz import schemas
from cobra_viz.scene import SCENE


def last_scene(bag: Path, at: float | None = None) -> tuple[dict, object]:
    """(entities of the last /scene/robot by id, the terrain mesh) of a recorded bag; with
    ``at``, the last frame stamped at or before ``at`` s of sim time."""
    from mcap.reader import make_reader
    files = sorted(Path(bag).glob("*.mcap"))
    if not files:
        raise FileNotFoundError(f"{bag}: no .mcap file (a bag of run_stack.py --record)")
    frames, terrain = [], None
    with open(files[0], "rb") as f:
        for _, channel, message in make_reader(f).iter_messages(topics=["/scene/robot", "/scene/terrain"]):
            if channel.topic == "/scene/terrain":
                terrain = message.data
            else:
                frames.append(message.data)
    if not frames or terrain is None:
        raise ValueError(f"{bag}: no scene in it (recorded before the scene existed, or too short)")
    entities = None
    for data in frames if at is not None else frames[-1:]:        # the bag's log times are wall time
        frame = {e.id: e for e in schemas.decode(data, SCENE).entities}
        stamp = frame["robot"].timestamp.sec + frame["robot"].timestamp.nanosec * 1e-9
        if entities is None or at is None or stamp <= at:
            entities = frame
    return entities, schemas.decode(terrain, SCENE).entities[0].triangles[0]


def _xyz(points) -> np.ndarray:
    return np.array([[p.x, p.y, p.z] for p in points]).reshape(-1, 3)


def render(bag: Path, out: Path, window: float = 1.5, at: float | None = None) -> Path:
    """Draw the last frame (at or before ``at`` s of sim time) within ``window`` m of the robot
    to ``out`` (PNG)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import PolyCollection  # noqa: F401  (mplot3d needs the 2-D kinds)
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    entities, mesh = last_scene(bag, at)
    robot, taxels = entities["robot"], entities["taxels"]
    centres = np.array([[c.pose.position.x, c.pose.position.y, c.pose.position.z] for c in robot.cylinders])
    cx, cy = centres[:, 0].mean(), centres[:, 1].mean()
    pts, idx = _xyz(mesh.points), np.asarray(mesh.indices).reshape(-1, 3)
    near = (np.abs(pts[idx][:, :, 0] - cx) < window).all(1) & (np.abs(pts[idx][:, :, 1] - cy) < window).all(1)
    tris = pts[idx[near]]
    colours = np.array([[c.r, c.g, c.b] for c in mesh.colors])[idx[near][:, 0]] if len(mesh.colors) else None

    fig = plt.figure(figsize=(8, 6), dpi=110)
    ax = fig.add_subplot(projection="3d", computed_zorder=False)     # the body drawn over the ground
    ax.add_collection3d(Poly3DCollection(tris, facecolors=colours, edgecolors="none", alpha=0.75, zorder=1))
    # the links: capsules drawn as thick segments between their end spheres
    ends = np.array([[s.pose.position.x, s.pose.position.y, s.pose.position.z] for s in robot.spheres[:2 * len(centres)]])
    for a, b in ends.reshape(-1, 2, 3):
        ax.plot(*np.stack([a, b]).T, color="0.55", linewidth=7, solid_capstyle="round", zorder=3)
    joints = robot.spheres[2 * len(centres):]
    if joints:
        j = np.array([[s.pose.position.x, s.pose.position.y, s.pose.position.z] for s in joints])
        ax.scatter(*j.T, c=[(s.color.r, s.color.g, s.color.b) for s in joints], s=40, depthshade=False, zorder=4)
    t = np.array([[s.pose.position.x, s.pose.position.y, s.pose.position.z] for s in taxels.spheres])
    ax.scatter(*t.T, c=[(s.color.r, s.color.g, s.color.b) for s in taxels.spheres], s=5, depthshade=False, zorder=5)
    for name, colour in (("trail", "gold"), ("plan", "c")):
        for line in entities[name].lines:
            p = _xyz(line.points)
            keep = (np.abs(p[:, 0] - cx) < window) & (np.abs(p[:, 1] - cy) < window)
            if keep.sum() >= 2:
                ax.plot(*p[keep].T, color=colour, linewidth=2, zorder=2)
    z0 = tris[:, :, 2].min() if len(tris) else centres[:, 2].min() - 0.2
    ax.set(xlim=(cx - window, cx + window), ylim=(cy - window, cy + window), zlim=(z0, z0 + 2 * window / 3),
           xlabel="x (m)", ylabel="y (m)", zlabel="z (m)")
    ax.set_box_aspect((1, 1, 1 / 3))
    ax.view_init(elev=50, azim=-60)
    label = robot.texts[0].text if robot.texts else ""
    ax.set_title(f"the live view's scene, t = {robot.timestamp.sec + robot.timestamp.nanosec * 1e-9:.1f} s"
                 f"{': ' + label if label else ''}\nlinks (grey), taxels blue to red by force, joints by gait, "
                 "CoM trail (gold), A* plan (cyan)", fontsize=9)
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, bbox_inches="tight")
    plt.close(fig)
    return out
