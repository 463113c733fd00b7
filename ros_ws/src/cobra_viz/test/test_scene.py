"""The scene core (cobra_viz.scene) on a simulated robot: link poses fitted to the taxels, the
entities of a frame, the throttle, the terrain mesh and the message types."""

import math

import numpy as np
import pytest
from rclpy.serialization import serialize_message
from std_msgs.msg import UInt8MultiArray

from cobra_common.contract import N_JOINTS, N_LINKS, N_TAXELS
from cobra_local_nav.gaits import gait_names
from cobra_local_nav.open_loop import GaitRunner
from cobra_sim import ros_io
from cobra_sim.env import CobraTerrainEnv
from cobra_viz import schemas
from cobra_viz.scene import FORCE_FULL_SCALE, SCENE, SCENE_TOPICS, SceneBuilder


@pytest.fixture(scope="module")
def moving():
    """A robot 2 s into sidewinding on T1 (bent, touching the ground), and its builder."""
    env = CobraTerrainEnv(terrain="T1", terrain_seed=100000)
    env.reset(seed=0)
    GaitRunner(env.sim, "sidewinding").run(2.0, tactile=False)
    return env.sim, SceneBuilder(env.world, env.sim.layout, env.sim.params.link_length, gait_names())


def messages(sim):
    ns = int(round(sim.time * 1e9))
    pos, yaw = sim.robot_pose()
    return (serialize_message(ros_io.odom_msg(ns, pos, yaw, np.zeros(3), 0.0)),
            serialize_message(ros_io.tactile_msg(ns, sim.taxel_positions(), sim.tactile(), sim.layout.link)))


def test_link_poses_fitted_to_the_taxels_are_the_simulations(moving):
    sim, scene = moving
    odom, tactile = messages(sim)
    scene.update("/odom", odom, 0.0)
    scene.update("/tactile", tactile, 0.0)
    poses = scene.link_poses()
    assert len(poses) == N_LINKS
    body_ids = sim.info.link_body_ids
    for (R, centre), xpos, xmat in zip(poses, sim.data.xpos[body_ids], sim.data.xmat[body_ids]):
        assert np.linalg.norm(centre - xpos) < 1e-5
        assert np.allclose(R, xmat.reshape(3, 3), atol=1e-5)
    # the chain is bent: the fit is not trivially the straight body
    assert np.ptp([R[1, 0] for R, _ in poses]) > 0.3


def test_a_frame_holds_the_capsules_the_taxels_the_gaits_the_plan_and_the_transforms(moving):
    sim, scene = moving
    odom, tactile = messages(sim)
    scene.last_emit = -math.inf
    scene.update("/local_nav/gait_selection", serialize_message(UInt8MultiArray(data=[0] * 5 + [1] * 6)), 0.0)
    scene.update("/odom", odom, 0.0)
    out = scene.update("/tactile", tactile, 10.0)
    assert {t for t, *_ in out} == {"/scene/robot", "/scene/tf", "/scene/tactile_image"}
    frame = {t: schemas.decode(data, kind) for t, kind, data, _ in out}
    entities = {e.id: e for e in frame["/scene/robot"].entities}
    robot, taxels = entities["robot"], entities["taxels"]
    assert len(robot.cylinders) == N_LINKS and len(robot.spheres) == 2 * N_LINKS + N_JOINTS
    assert len(taxels.spheres) == N_TAXELS
    forces = scene.taxels[1]                             # as /tactile carried them
    assert (forces > 0).any() and (forces == 0).any()
    red = np.array([s.color.r for s in taxels.spheres])
    assert np.allclose(red, 0.2 + 0.8 * np.clip(forces / FORCE_FULL_SCALE, 0, 1))   # red grows with force
    joint_colours = {(s.color.r, s.color.g, s.color.b) for s in robot.spheres[2 * N_LINKS:]}
    assert len(joint_colours) == 2                       # two gaits, one colour each
    assert robot.texts[0].text.split() == [n[:4] for n in [gait_names()[0]] * 5 + [gait_names()[1]] * 6]
    (_, odom_tf), = [(t.parent_frame_id, t) for t in frame["/scene/tf"].transforms if t.child_frame_id == "base_link"]
    pos, _ = sim.robot_pose()
    assert np.allclose([odom_tf.translation.x, odom_tf.translation.y, odom_tf.translation.z], pos)
    image = frame["/scene/tactile_image"]
    assert (image.height, image.width, image.encoding) == (23, 9, "rgb8")     # 23 rings of 9 taxels


def test_frames_are_throttled_to_the_period_of_wall_time(moving):
    sim, scene = moving
    odom, tactile = messages(sim)
    scene.last_emit = -math.inf
    frames = 0
    for k in range(200):                                   # 2 s of wall time, a message every 10 ms
        frames += sum(t == "/scene/robot" for t, *_ in scene.update("/tactile" if k % 2 else "/odom",
                                                                     tactile if k % 2 else odom, k * 0.01))
    assert 19 <= frames <= 21                              # period 0.1 s: 10 Hz


def test_the_terrain_mesh_is_sent_once_and_bounded(moving):
    sim, _ = moving
    scene = SceneBuilder(sim_world := CobraTerrainEnv(terrain="T5", terrain_seed=100001).world, sim.layout,
                         sim.params.link_length, gait_names(), max_vertices=5000)
    odom, tactile = messages(sim)
    scene.terrain()                                        # built ahead (run_stack.py does), still sent once
    first = scene.update("/odom", odom, 0.0)
    assert [t for t, *_ in first] == ["/scene/terrain"]
    assert all(t != "/scene/terrain" for t, *_ in scene.update("/odom", odom, 0.01))
    mesh = schemas.decode(first[0][2], SCENE).entities[0].triangles[0]
    z = np.array([p.z for p in mesh.points])
    assert len(mesh.points) <= 5000 and len(mesh.indices) % 3 == 0 and mesh.indices.max() < len(mesh.points)
    assert z.min() >= sim_world.heights.min() - 1e-9 and z.max() <= sim_world.heights.max() + 1e-9
    assert np.ptp(z) > 0.5 * np.ptp(sim_world.heights)     # the ridges are in it


def test_every_scene_type_has_a_ros2msg_schema_naming_each_type_it_uses():
    text = schemas.schema_text(SCENE)
    for used in ("foxglove_msgs/SceneEntity", "foxglove_msgs/CylinderPrimitive", "foxglove_msgs/SpherePrimitive",
                 "foxglove_msgs/LinePrimitive", "foxglove_msgs/TriangleListPrimitive", "foxglove_msgs/TextPrimitive",
                 "geometry_msgs/Pose", "builtin_interfaces/Time"):
        assert f"MSG: {used}\n" in text, used
    assert "\ntime " not in text                     # ROS 2 names, not ROS 1's time/duration
    for topic, kind in SCENE_TOPICS.items():
        assert schemas.schema_text(kind)
