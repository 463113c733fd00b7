"""The message types the view speaks: ROS 2 Jazzy's (rosbags' type store) and Foxglove's scene
schemas as the ``foxglove_msgs`` ROS 2 package defines them, so that the live view and the bag
carry one encoding (CDR, with ``ros2msg`` schemas) and Foxglove's 3D panel reads both.

``foxglove_msgs`` is not on any registry here (BRIEF §4), so its definitions are written out
below, field for field as the Foxglove schema reference gives them
(https://docs.foxglove.dev/docs/visualization/message-schemas/scene-update and the pages it
links); rosbags' ``get_types_from_msg`` turns them into types, and ``generate_msgdef`` into the
concatenated schema text that MCAP and the Foxglove WebSocket protocol carry.
"""

from __future__ import annotations

from functools import lru_cache

FOXGLOVE_MSGS = {
    "Color": "float64 r\nfloat64 g\nfloat64 b\nfloat64 a\n",
    "KeyValuePair": "string key\nstring value\n",
    "ArrowPrimitive": ("geometry_msgs/Pose pose\nfloat64 shaft_length\nfloat64 shaft_diameter\n"
                       "float64 head_length\nfloat64 head_diameter\nfoxglove_msgs/Color color\n"),
    "CubePrimitive": "geometry_msgs/Pose pose\ngeometry_msgs/Vector3 size\nfoxglove_msgs/Color color\n",
    "SpherePrimitive": "geometry_msgs/Pose pose\ngeometry_msgs/Vector3 size\nfoxglove_msgs/Color color\n",
    "CylinderPrimitive": ("geometry_msgs/Pose pose\ngeometry_msgs/Vector3 size\nfloat64 bottom_scale\n"
                          "float64 top_scale\nfoxglove_msgs/Color color\n"),
    "LinePrimitive": ("uint8 LINE_STRIP=0\nuint8 LINE_LOOP=1\nuint8 LINE_LIST=2\nuint8 type\n"
                      "geometry_msgs/Pose pose\nfloat64 thickness\nbool scale_invariant\n"
                      "geometry_msgs/Point[] points\nfoxglove_msgs/Color color\nfoxglove_msgs/Color[] colors\n"
                      "uint32[] indices\n"),
    "TriangleListPrimitive": ("geometry_msgs/Pose pose\ngeometry_msgs/Point[] points\nfoxglove_msgs/Color color\n"
                              "foxglove_msgs/Color[] colors\nuint32[] indices\n"),
    "TextPrimitive": ("geometry_msgs/Pose pose\nbool billboard\nfloat64 font_size\nbool scale_invariant\n"
                      "foxglove_msgs/Color color\nstring text\n"),
    "ModelPrimitive": ("geometry_msgs/Pose pose\ngeometry_msgs/Vector3 scale\nfoxglove_msgs/Color color\n"
                       "bool override_color\nstring url\nstring media_type\nuint8[] data\n"),
    "SceneEntityDeletion": ("uint8 MATCHING_ID=0\nuint8 ALL=1\nbuiltin_interfaces/Time timestamp\nuint8 type\n"
                            "string id\n"),
    "SceneEntity": ("builtin_interfaces/Time timestamp\nstring frame_id\nstring id\n"
                    "builtin_interfaces/Duration lifetime\nbool frame_locked\nfoxglove_msgs/KeyValuePair[] metadata\n"
                    "foxglove_msgs/ArrowPrimitive[] arrows\nfoxglove_msgs/CubePrimitive[] cubes\n"
                    "foxglove_msgs/SpherePrimitive[] spheres\nfoxglove_msgs/CylinderPrimitive[] cylinders\n"
                    "foxglove_msgs/LinePrimitive[] lines\nfoxglove_msgs/TriangleListPrimitive[] triangles\n"
                    "foxglove_msgs/TextPrimitive[] texts\nfoxglove_msgs/ModelPrimitive[] models\n"),
    "SceneUpdate": "foxglove_msgs/SceneEntityDeletion[] deletions\nfoxglove_msgs/SceneEntity[] entities\n",
    "FrameTransform": ("builtin_interfaces/Time timestamp\nstring parent_frame_id\nstring child_frame_id\n"
                       "geometry_msgs/Vector3 translation\ngeometry_msgs/Quaternion rotation\n"),
    "FrameTransforms": "foxglove_msgs/FrameTransform[] transforms\n",
}


@lru_cache(maxsize=1)
def typestore():
    """rosbags' ROS 2 Jazzy type store with the foxglove_msgs types added."""
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore
    store = get_typestore(Stores.ROS2_JAZZY)
    types = {}
    for name, text in FOXGLOVE_MSGS.items():
        types.update(get_types_from_msg(text, f"foxglove_msgs/msg/{name}"))
    store.register(types)
    return store


def schema_text(typename: str) -> str:
    """The ``ros2msg`` schema of ``typename`` (its definition, then each type it uses)."""
    return typestore().generate_msgdef(typename, ros_version=2)[0]


def decode(data: bytes, typename: str):
    return typestore().deserialize_cdr(bytes(data), typename)


def encode(msg, typename: str) -> bytes:
    return bytes(typestore().serialize_cdr(msg, typename))


def types():
    """The message classes by short name: ``types().SceneEntity`` and so on."""
    store = typestore()

    class _T:
        def __getattr__(self, name):
            for pkg in ("foxglove_msgs", "geometry_msgs", "builtin_interfaces", "std_msgs", "sensor_msgs"):
                key = f"{pkg}/msg/{name}"
                if key in store.types:
                    return store.types[key]
            raise AttributeError(name)
    return _T()
