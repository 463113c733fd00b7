"""Build the COBRA MuJoCo model in code with ``mujoco.MjSpec`` from the robot YAML.

Kinematic chain (head first). Link i is a capsule along its local x axis, which points
toward the head; the body origin is the capsule's centre. Link 0 (the head, IMU site) carries
the free joint; link i+1 hangs at x = -L from link i through hinge ``joint_{i+1}`` placed
midway, with axes alternating yaw (local z) and pitch (local y) starting from
``robot.first_joint_axis``. Joints are driven by effort (``motor``) actuators: the PID in
cobra_joint_ctrl closes the loop, not MuJoCo servos.

The world is a heightfield geom named ``terrain``; its friction wins over the shell's
(geom priority), so a terrain preset sets the ground's friction. ``touch_reference=True``
adds one MuJoCo ``<touch>`` site sensor per taxel: the slow reference of the benchmark.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from cobra_common.contract import joint_name
from cobra_sim.params import RobotParams
from cobra_sim.tactile import TaxelLayout
from cobra_sim.worlds import World

ROBOT_RGBA = [0.85, 0.55, 0.15, 1.0]
HEAD_RGBA = [0.2, 0.35, 0.8, 1.0]


@dataclass(frozen=True)
class ModelInfo:
    """Indices into the compiled model that the simulation core needs."""

    link_body_ids: np.ndarray     # (n_links,) body id of each link, head first
    link_geom_ids: np.ndarray     # (n_links,) capsule geom id of each link
    joint_qpos_adr: np.ndarray    # (n_joints,)
    joint_dof_adr: np.ndarray     # (n_joints,)
    imu_site_id: int
    terrain_geom_id: int
    n_touch: int                  # number of <touch> reference sensors (0 normally)


def link_name(i: int) -> str:
    return f"link_{i + 1}"


def build_spec(params: RobotParams, world: World, touch_reference: bool = False,
               layout: TaxelLayout | None = None) -> mujoco.MjSpec:
    r, sim = params.robot, params.simulation
    spec = mujoco.MjSpec()
    spec.modelname = "cobra"
    spec.compiler.degree = False          # every angle here is in radians (REP-103)
    spec.option.timestep = sim["physics_dt"]
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    spec.option.cone = mujoco.mjtCone.mjCONE_PYRAMIDAL
    spec.visual.global_.offwidth = 1280
    spec.visual.global_.offheight = 720

    _add_world(spec, world)

    L, rad = params.link_length, r["link_radius"]
    half = L / 2 - rad                              # capsule segment half-length
    masses = params.link_masses()
    is_yaw = params.joint_is_yaw()
    start = world.default_start()
    parent = spec.worldbody
    for i in range(r["n_links"]):
        pos = [start[0], start[1], float(world.height_at(*start)) + rad + 0.05] if i == 0 else [-L, 0, 0]
        body = parent.add_body(name=link_name(i), pos=pos)
        if i == 0:
            body.add_freejoint(name="root")
            body.add_site(name="imu", pos=r["imu_site"], size=[0.01, 0, 0])
        else:
            j = i - 1
            body.add_joint(name=joint_name(j), type=mujoco.mjtJoint.mjJNT_HINGE,
                           pos=[L / 2, 0, 0], axis=[0, 0, 1] if is_yaw[j] else [0, 1, 0],
                           range=[-r["joint_range"], r["joint_range"]],
                           damping=r["joint_damping"], frictionloss=r["joint_frictionloss"],
                           armature=r["armature"])
        body.add_geom(name=f"{link_name(i)}_shell", type=mujoco.mjtGeom.mjGEOM_CAPSULE,
                      fromto=[-half, 0, 0, half, 0, 0], size=[rad, 0, 0], mass=masses[i],
                      friction=[r["shell_friction"], 0.005, 0.0001], condim=3,
                      rgba=HEAD_RGBA if i == 0 else ROBOT_RGBA)
        parent = body

    for j in range(params.n_joints):
        act = spec.add_actuator(name=f"{joint_name(j)}_motor", target=joint_name(j),
                                trntype=mujoco.mjtTrn.mjTRN_JOINT)
        act.set_to_motor()
        act.ctrllimited = 1
        act.ctrlrange = [-r["torque_limit"], r["torque_limit"]]

    for kind, name in ((mujoco.mjtSensor.mjSENS_FRAMEQUAT, "imu_orientation"),
                       (mujoco.mjtSensor.mjSENS_GYRO, "imu_gyro"),
                       (mujoco.mjtSensor.mjSENS_ACCELEROMETER, "imu_accel")):
        sensor = spec.add_sensor(name=name, type=kind, objname="imu")
        sensor.objtype = mujoco.mjtObj.mjOBJ_SITE

    if touch_reference:
        _add_touch_sensors(spec, params, layout or TaxelLayout.from_params(params))
    return spec


def _add_heightfield(spec: mujoco.MjSpec, name: str, h: np.ndarray, cell: float, corner: tuple[float, float],
                     friction: float, material: str, rgba=None) -> None:
    """One heightfield geom ``name`` with heights ``h`` (rows along y) from world ``corner``."""
    lo, hi = float(h.min()), float(h.max())
    span = max(hi - lo, 1e-3)
    ny, nx = h.shape
    sx, sy = (nx - 1) * cell, (ny - 1) * cell
    spec.add_hfield(name=name, nrow=ny, ncol=nx, size=[sx / 2, sy / 2, span, 0.5],
                    userdata=((h - lo) / span).astype(np.float32).ravel().tolist())
    geom = spec.worldbody.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_HFIELD, hfieldname=name,
                                   pos=[corner[0] + sx / 2, corner[1] + sy / 2, lo],
                                   friction=[friction, 0.005, 0.0001], priority=1, material=material)
    if rgba is not None:
        geom.rgba = rgba


def _add_world(spec: mujoco.MjSpec, world: World) -> None:
    """The ground: one heightfield geom ``terrain``; a patchwork's, one per patch (friction is
    per geom), ``terrain`` the first and ``terrain_<row>_<col>`` the others, sharing their
    border samples."""
    h = world.heights
    sx, sy = world.size
    tex = spec.add_texture(name="grid", type=mujoco.mjtTexture.mjTEXTURE_2D,
                           builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER, width=256, height=256,
                           rgb1=[0.42, 0.40, 0.36], rgb2=[0.36, 0.34, 0.31])
    mat = spec.add_material(name="ground", texrepeat=[sx / 2, sy / 2])
    mat.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = tex.name
    p = world.patches
    if p is None:
        _add_heightfield(spec, "terrain", h, world.cell, world.origin, world.friction, "ground")
    else:
        per = int(round(p.size / world.cell))
        shades = np.linspace(0.75, 1.25, len(p.kinds))          # a tint per kind, to see the patches
        for r, c in np.ndindex(p.grid.shape):
            k = int(p.grid[r, c])
            name = "terrain" if (r, c) == (0, 0) else f"terrain_{r}_{c}"
            _add_heightfield(spec, name, h[r * per:(r + 1) * per + 1, c * per:(c + 1) * per + 1], world.cell,
                             (p.origin[0] + c * p.size, p.origin[1] + r * p.size), p.friction[k], "ground",
                             rgba=[shades[k], shades[k], 1.0, 1.0])
    hi = float(h.max())
    spec.worldbody.add_light(name="sun", pos=[world.center[0], world.center[1], hi + 30],
                             dir=[0.2, 0.2, -1], type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL,
                             castshadow=0)


def _add_touch_sensors(spec: mujoco.MjSpec, params: RobotParams, layout: TaxelLayout) -> None:
    """One site + <touch> sensor per taxel: the per-physics-step built-in we compare against."""
    rad = params.robot["link_radius"]
    site_r = 0.5 * np.pi * rad / max(layout.taxels_per_ring, 1) + 0.01
    bodies = {b.name: b for b in spec.bodies}
    for k in range(layout.n_taxels):
        body = bodies[link_name(int(layout.link[k]))]
        pos = [layout.axial[k], rad * np.cos(layout.angle[k]), rad * np.sin(layout.angle[k])]
        body.add_site(name=f"taxel_{k}", pos=pos, size=[site_r, 0, 0])
        spec.add_sensor(name=f"touch_{k}", type=mujoco.mjtSensor.mjSENS_TOUCH,
                        objname=f"taxel_{k}", objtype=mujoco.mjtObj.mjOBJ_SITE)


def compile_model(spec: mujoco.MjSpec, params: RobotParams) -> tuple[mujoco.MjModel, ModelInfo]:
    model = spec.compile()
    n_links = params.robot["n_links"]
    body_ids = np.array([model.body(link_name(i)).id for i in range(n_links)])
    geom_ids = np.array([model.geom(f"{link_name(i)}_shell").id for i in range(n_links)])
    jids = [model.joint(joint_name(j)).id for j in range(params.n_joints)]
    info = ModelInfo(link_body_ids=body_ids, link_geom_ids=geom_ids,
                     joint_qpos_adr=model.jnt_qposadr[jids].copy(),
                     joint_dof_adr=model.jnt_dofadr[jids].copy(),
                     imu_site_id=model.site("imu").id, terrain_geom_id=model.geom("terrain").id,
                     n_touch=int(sum(model.sensor_type == mujoco.mjtSensor.mjSENS_TOUCH)))
    return model, info


def build_model(params: RobotParams, world: World, touch_reference: bool = False):
    """Compile the robot on ``world``: returns (MjModel, ModelInfo, MjSpec)."""
    spec = build_spec(params, world, touch_reference)
    model, info = compile_model(spec, params)
    return model, info, spec
