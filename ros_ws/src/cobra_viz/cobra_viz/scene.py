"""The 3D scene of a running stack, built from the contract topics as they come off the wire.

``SceneBuilder.update(topic, data, now)`` takes one serialized (CDR) message of a contract topic
and the wall time; it keeps what the scene needs and, at most every ``period`` seconds of wall
time, answers the scene's messages: ``(topic, type, CDR bytes, stamp ns)``. Everything is in
Foxglove's schemas, as the ``foxglove_msgs`` ROS 2 types (cobra_viz.schemas):

- ``/scene/terrain`` (SceneUpdate, once, and again on ``terrain()``): the cave's or terrain's
  heightfield as a triangle mesh in ``map``, coloured by height, sampled every ``stride`` cells
  so that it stays under ``max_vertices``;
- ``/scene/robot`` (SceneUpdate, each frame, stamped with the /tactile it drew the body from): the 12 links as capsules (a cylinder and two
  spheres), the 207 taxels as spheres coloured by force, the gait each joint follows as the
  colour of a sphere on the joint and a label over the head, the A* plan, the waypoint and the
  CoM trail;
- ``/scene/tf`` (FrameTransforms, each frame): map -> odom (the identity: ground truth stands
  in for localization) and odom -> base_link from /odom;
- ``/scene/tactile_image`` (sensor_msgs/Image, rgb8, each frame): the skin unrolled, one row per
  taxel ring (head at the top), one column per taxel around the ring, coloured by force.

Link poses come from the taxels: /tactile gives every taxel's position in odom, and the layout
(cobra_sim.tactile.TaxelLayout, from robot.yaml) its position in its link's frame, so each
link's pose is the rigid fit of one set onto the other (Kabsch). It is exact for a rigid link:
the sim computes the taxels from the link poses in the same way.
"""

from __future__ import annotations

import math

import numpy as np

from cobra_viz import schemas

SCENE = "foxglove_msgs/msg/SceneUpdate"
TRANSFORMS = "foxglove_msgs/msg/FrameTransforms"
IMAGE = "sensor_msgs/msg/Image"
SCENE_TOPICS = {"/scene/terrain": SCENE, "/scene/robot": SCENE, "/scene/tf": TRANSFORMS, "/scene/tactile_image": IMAGE}
INPUTS = {"/odom": "nav_msgs/msg/Odometry", "/tactile": "sensor_msgs/msg/PointCloud2",
          "/plan": "nav_msgs/msg/Path", "/waypoint": "geometry_msgs/msg/PoseStamped",
          "/local_nav/gait_selection": "std_msgs/msg/UInt8MultiArray"}
GAIT_COLOURS = [(0.12, 0.47, 0.71), (1.0, 0.5, 0.05), (0.17, 0.63, 0.17), (0.84, 0.15, 0.16),
                (0.58, 0.4, 0.74), (0.55, 0.34, 0.29), (0.89, 0.47, 0.76), (0.5, 0.5, 0.5)]
FORCE_FULL_SCALE = 5.0       # N: a taxel at this force or more is drawn full red (the 6 kg body spreads about 60 N)


def kabsch(local: np.ndarray, world: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(R, t) with world ~ R @ local + t, least squares, R a proper rotation."""
    lc, wc = local.mean(0), world.mean(0)
    u, _, vt = np.linalg.svd((world - wc).T @ (local - lc))
    d = np.sign(np.linalg.det(u @ vt)) or 1.0
    R = u @ np.diag([1.0, 1.0, d]) @ vt
    return R, wc - R @ lc


def quat_of(R: np.ndarray) -> tuple[float, float, float, float]:
    """(x, y, z, w) of a rotation matrix."""
    w = math.sqrt(max(0.0, 1.0 + R[0, 0] + R[1, 1] + R[2, 2])) / 2
    x = math.copysign(math.sqrt(max(0.0, 1.0 + R[0, 0] - R[1, 1] - R[2, 2])) / 2, R[2, 1] - R[1, 2])
    y = math.copysign(math.sqrt(max(0.0, 1.0 - R[0, 0] + R[1, 1] - R[2, 2])) / 2, R[0, 2] - R[2, 0])
    z = math.copysign(math.sqrt(max(0.0, 1.0 - R[0, 0] - R[1, 1] + R[2, 2])) / 2, R[1, 0] - R[0, 1])
    return x, y, z, w


Z_TO_X = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])   # a cylinder's z onto the link's x


class SceneBuilder:
    def __init__(self, world, layout, link_length: float, gait_names: list[str], period: float = 0.1,
                 trail_step: float = 0.05, trail_points: int = 5000, max_vertices: int = 120_000):
        self.world, self.layout, self.gaits = world, layout, list(gait_names)
        self.period, self.trail_step, self.trail_points = float(period), float(trail_step), int(trail_points)
        self.max_vertices = int(max_vertices)
        self.radius, self.half = float(layout.radius), float(link_length) / 2 - float(layout.radius)
        self.n_links = int(layout.link.max()) + 1
        self.local = layout.local_positions()
        self.link_taxels = [np.flatnonzero(layout.link == i) for i in range(self.n_links)]
        self.T = schemas.types()
        self.odom = None                      # (stamp ns, position (3,), quaternion (x, y, z, w))
        self.taxels = None                    # (positions (N, 3), forces (N,)) of the last frame
        self.taxel_stamp = 0                  # ns, the /tactile header stamp of the last frame
        self._raw: dict[str, bytes] = {}      # the last /odom and /tactile, not yet decoded
        self.plan: list[tuple[float, float, float]] = []
        self.waypoint = None
        self.selection = None
        self.trail: list[tuple[float, float, float]] = []     # the CoM, sampled at the frames
        self.last_emit = -math.inf
        self.frames = 0
        self._terrain = None                  # the mesh message, built once
        self._terrain_sent = False            # answered by update() once, with the first message

    # ------------------------------------------------------------------ inputs
    def update(self, topic: str, data: bytes, now: float) -> list[tuple[str, str, bytes, int]]:
        """Take one message; the scene's messages when a frame is due (else [])."""
        kind = INPUTS.get(topic)
        if kind is None:
            return []
        if topic in ("/tactile", "/odom"):     # the fast ones: decoded only when a frame is drawn
            self._raw[topic] = data
        else:
            msg = schemas.decode(data, kind)
            if topic == "/plan":
                self.plan = [(s.pose.position.x, s.pose.position.y, s.pose.position.z) for s in msg.poses]
            elif topic == "/waypoint":
                self.waypoint = (msg.pose.position.x, msg.pose.position.y, msg.pose.position.z)
            else:
                self.selection = np.asarray(msg.data, np.int64)
        out = [] if self._terrain_sent else [self.terrain()]
        self._terrain_sent = True
        if len(self._raw) == 2 and now - self.last_emit >= self.period:
            self.last_emit = now
            self._decode_fast()
            self.frames += 1
            out += [("/scene/robot", SCENE, self.robot_scene(), self.taxel_stamp),
                    ("/scene/tf", TRANSFORMS, self.transforms(), self.odom[0]),
                    ("/scene/tactile_image", IMAGE, self.tactile_image(), self.taxel_stamp)]
        return out

    def _decode_fast(self) -> None:
        msg = schemas.decode(self._raw["/odom"], INPUTS["/odom"])
        p, q = msg.pose.pose.position, msg.pose.pose.orientation
        stamp = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
        self.odom = (stamp, np.array([p.x, p.y, p.z]), (q.x, q.y, q.z, q.w))
        if not self.trail or math.dist(self.trail[-1], self.odom[1]) >= self.trail_step:
            self.trail.append(tuple(self.odom[1]))
            del self.trail[:-self.trail_points]
        cloud = schemas.decode(self._raw["/tactile"], INPUTS["/tactile"])
        self.taxel_stamp = cloud.header.stamp.sec * 1_000_000_000 + cloud.header.stamp.nanosec
        self.taxels = self._cloud(cloud)

    def _cloud(self, msg):
        fields = {f.name: f.offset for f in msg.fields}
        raw = np.frombuffer(bytes(msg.data), np.uint8).reshape(-1, msg.point_step)
        f32 = lambda off: raw[:, off:off + 4].copy().view("<f4")[:, 0]     # noqa: E731
        xyz = np.stack([f32(fields[k]) for k in ("x", "y", "z")], axis=1).astype(float)
        return xyz, f32(fields["force"]).astype(float)

    # ------------------------------------------------------------------ outputs
    def _pose(self, p=(0.0, 0.0, 0.0), q=(0.0, 0.0, 0.0, 1.0)):
        T = self.T
        return T.Pose(position=T.Point(x=float(p[0]), y=float(p[1]), z=float(p[2])),
                      orientation=T.Quaternion(x=float(q[0]), y=float(q[1]), z=float(q[2]), w=float(q[3])))

    def _colour(self, r, g, b, a=1.0):
        return self.T.Color(r=float(r), g=float(g), b=float(b), a=float(a))

    def _time(self, ns: int):
        return self.T.Time(sec=int(ns // 1_000_000_000), nanosec=int(ns % 1_000_000_000))

    def _entity(self, ns: int, frame: str, ident: str, **prims):
        T = self.T
        kinds = ("arrows", "cubes", "spheres", "cylinders", "lines", "triangles", "texts", "models")
        return T.SceneEntity(timestamp=self._time(ns), frame_id=frame, id=ident,
                             lifetime=T.Duration(sec=0, nanosec=0), frame_locked=False, metadata=[],
                             **{k: prims.get(k, []) for k in kinds})

    def _line(self, points, colour, thickness=0.05):
        T = self.T
        return T.LinePrimitive(type=0, pose=self._pose(), thickness=thickness, scale_invariant=False,
                               points=[T.Point(x=float(x), y=float(y), z=float(z)) for x, y, z in points],
                               color=colour, colors=[], indices=np.zeros(0, np.uint32))

    def _sphere(self, p, d, colour, q=(0.0, 0.0, 0.0, 1.0)):
        return self.T.SpherePrimitive(pose=self._pose(p, q), size=self.T.Vector3(x=d, y=d, z=d), color=colour)

    def link_poses(self) -> list[tuple[np.ndarray, np.ndarray]]:
        """(R, centre) of every link, fitted to its taxels."""
        xyz = self.taxels[0]
        return [kabsch(self.local[ids], xyz[ids]) for ids in self.link_taxels]

    def robot_scene(self) -> bytes:
        T = self.T
        ns = self.taxel_stamp                 # the body drawn is the taxels' (the trail is /odom's)
        xyz, force = self.taxels
        poses = self.link_poses()
        body = self._colour(0.75, 0.75, 0.78)
        cylinders, spheres = [], []
        for R, c in poses:
            cylinders.append(T.CylinderPrimitive(pose=self._pose(c, quat_of(R @ Z_TO_X)),
                                                 size=T.Vector3(x=2 * self.radius, y=2 * self.radius, z=2 * self.half),
                                                 bottom_scale=1.0, top_scale=1.0, color=body))
            spheres += [self._sphere(c + s * self.half * R[:, 0], 2 * self.radius, body) for s in (1.0, -1.0)]
        taxels = [self._sphere(p, 0.022, self._colour(*c)) for p, c in zip(xyz, self._force_rgb(force))]
        joints, label = [], ""
        if self.selection is not None and len(self.selection) == len(poses) - 1:
            for j, g in enumerate(self.selection):
                (Ra, ca), (Rb, cb) = poses[j], poses[j + 1]
                at = (ca - (self.half + self.radius) * Ra[:, 0] + cb + (self.half + self.radius) * Rb[:, 0]) / 2
                joints.append(self._sphere(at, 2.3 * self.radius, self._colour(*GAIT_COLOURS[int(g) % len(GAIT_COLOURS)])))
            names = [self.gaits[g] if 0 <= g < len(self.gaits) else f"gait {g}" for g in self.selection]
            label = names[0] if len(set(names)) == 1 else " ".join(n[:4] for n in names)
        head = poses[0][1] + np.array([0.0, 0.0, 0.35])
        text = T.TextPrimitive(pose=self._pose(head), billboard=True, font_size=14.0, scale_invariant=True,
                               color=self._colour(1, 1, 1), text=label)
        entities = [self._entity(ns, "odom", "robot", cylinders=cylinders, spheres=spheres + joints, texts=[text]),
                    self._entity(ns, "odom", "taxels", spheres=taxels),
                    self._entity(ns, "odom", "trail", lines=[self._line(self.trail, self._colour(1, 0.85, 0.1), 0.03)]
                                 if len(self.trail) >= 2 else [])]
        plan_lines = [self._line([(x, y, z + 0.1) for x, y, z in self.plan], self._colour(0.1, 0.9, 0.9), 0.08)] \
            if len(self.plan) >= 2 else []
        goal = [self._sphere(self.waypoint, 0.3, self._colour(0.1, 0.9, 0.9, 0.8))] if self.waypoint else []
        entities.append(self._entity(ns, "map", "plan", lines=plan_lines, spheres=goal))
        return schemas.encode(T.SceneUpdate(deletions=[], entities=entities), SCENE)

    def _force_rgb(self, force: np.ndarray) -> np.ndarray:
        """Blue (no force) to red (FORCE_FULL_SCALE or more)."""
        v = np.clip(np.asarray(force) / FORCE_FULL_SCALE, 0.0, 1.0)[..., None]
        return np.concatenate([0.2 + 0.8 * v, 0.35 * (1 - v), 0.8 * (1 - v)], axis=-1)

    def tactile_image(self) -> bytes:
        ring, width = self.layout.ring, int(np.bincount(self.layout.ring).max())
        column = np.concatenate([np.arange(c) for c in np.bincount(ring)])
        rgb = np.zeros((int(ring.max()) + 1, width, 3))
        rgb[ring, column] = self._force_rgb(self.taxels[1])
        h, w = rgb.shape[:2]
        msg = self.T.Image(header=self.T.Header(stamp=self._time(self.taxel_stamp), frame_id="base_link"), height=h, width=w,
                           encoding="rgb8", is_bigendian=0, step=3 * w,
                           data=(255 * rgb).astype(np.uint8).ravel())
        return schemas.encode(msg, IMAGE)

    def transforms(self) -> bytes:
        T = self.T
        ns, p, q = self.odom
        tf = lambda parent, child, t, r: T.FrameTransform(      # noqa: E731
            timestamp=self._time(ns), parent_frame_id=parent, child_frame_id=child,
            translation=T.Vector3(x=float(t[0]), y=float(t[1]), z=float(t[2])),
            rotation=T.Quaternion(x=float(r[0]), y=float(r[1]), z=float(r[2]), w=float(r[3])))
        return schemas.encode(T.FrameTransforms(transforms=[tf("map", "odom", (0, 0, 0), (0, 0, 0, 1)),
                                                            tf("odom", "base_link", p, q)]), TRANSFORMS)

    def terrain(self) -> tuple[str, str, bytes, int]:
        """The heightfield's mesh message (built once)."""
        if self._terrain is None:
            self._terrain = schemas.encode(self.T.SceneUpdate(deletions=[], entities=[self._mesh()]), SCENE)
        return "/scene/terrain", SCENE, self._terrain, 0 if self.odom is None else self.odom[0]

    def _mesh(self):
        T, w = self.T, self.world
        ny, nx = w.heights.shape
        stride = max(1, math.ceil(math.sqrt(nx * ny / self.max_vertices)))
        h = w.heights[::stride, ::stride]
        my, mx = h.shape
        gx, gy = np.meshgrid(w.origin[0] + np.arange(mx) * stride * w.cell, w.origin[1] + np.arange(my) * stride * w.cell)
        lo, hi = float(h.min()), float(h.max())
        v = (h - lo) / max(hi - lo, 1e-9)
        k = np.arange(mx * my).reshape(my, mx)
        a, b, c, d = k[:-1, :-1].ravel(), k[:-1, 1:].ravel(), k[1:, :-1].ravel(), k[1:, 1:].ravel()
        indices = np.stack([a, b, d, a, d, c], axis=1).ravel().astype(np.uint32)
        Point, Color = T.Point, T.Color
        points = [Point(x=float(x), y=float(y), z=float(z)) for x, y, z in zip(gx.ravel(), gy.ravel(), h.ravel())]
        colours = [Color(r=0.35 + 0.4 * s, g=0.3 + 0.35 * s, b=0.25 + 0.2 * s, a=1.0) for s in v.ravel()]
        tri = T.TriangleListPrimitive(pose=self._pose(), points=points, color=self._colour(0.5, 0.45, 0.4),
                                      colors=colours, indices=indices)
        return self._entity(0, "map", "terrain", triangles=[tri])
