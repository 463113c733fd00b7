"""The observer's taps on the contract topics: --record (a rosbag2 bag, MCAP) and --foxglove
(the live view), both fed the messages as serialized CDR straight from the wire, and both fed
the 3D scene that cobra_viz.scene builds from the same messages."""

from __future__ import annotations

import collections
import time
from pathlib import Path

from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy

from cobra_common.contract import TOPIC_TYPES, Topic
from cobra_common.spin_ros import LATCHED_QOS

RECORD_DEPTH = 1000       # messages a tap's reader queue holds while this process is behind


# Every topic of the interface contract (BRIEF §3), for --record.
CONTRACT_TOPICS = TOPIC_TYPES
# The live view also carries the nodes' health (Foxglove's diagnostics panels read it).
LIVE_TOPICS = {**CONTRACT_TOPICS, Topic.DIAGNOSTICS: "diagnostic_msgs/msg/DiagnosticArray"}


class BagRecorder:
    """Writes topics to a rosbag2 bag with MCAP storage (rosbags); ros2 bag, PlotJuggler and
    Foxglove open it. The scene's foxglove_msgs types carry their definitions in the MCAP file."""

    def __init__(self, path: Path, topics: dict[str, str]):
        from rosbags.rosbag2 import StoragePlugin, Writer
        from cobra_viz.schemas import typestore
        self.writer = Writer(path, version=9, storage_plugin=StoragePlugin.MCAP)
        self.writer.open()
        self.connections = {topic: self.writer.add_connection(topic, kind, typestore=typestore())
                            for topic, kind in topics.items()}
        self.count = collections.Counter()

    def write(self, topic: str, data: bytes) -> None:
        conn = self.connections.get(topic)
        if conn is not None:
            self.writer.write(conn, time.time_ns(), data)
            self.count[topic] += 1

    def close(self) -> None:
        self.writer.close()


class ContractTap:
    """Raw subscriptions to the contract topics; each message goes to the bag and the live
    view (either may be None), and through the scene builder (None: no scene) to both.

    With a bag, every contract topic is subscribed for the whole run. Without one, only the
    scene's inputs are, and the other topics only while a Foxglove client subscribes to them
    (as foxglove_bridge does): a subscription costs the publishers and this process a delivery
    per message. ``sync()``, on the node's timer, follows the clients' subscriptions."""

    def __init__(self, node: Node, bag: BagRecorder | None = None, live=None, scene=None, sync_period: float = 0.25):
        from cobra_viz.scene import INPUTS
        self.node, self.bag, self.live, self.scene = node, bag, live, scene
        self.topics = CONTRACT_TOPICS if live is None else LIVE_TOPICS
        self.always = set(CONTRACT_TOPICS) if bag is not None else set(INPUTS) if scene is not None else set()
        self.subscriptions: dict = {}
        self.sync()
        if live is not None:
            node.create_timer(sync_period, self.sync)

    def sync(self) -> None:
        import importlib
        wanted = self.always | (self.live.wanted() & set(self.topics) if self.live is not None else set())
        for topic in set(self.subscriptions) - wanted:
            self.node.destroy_subscription(self.subscriptions.pop(topic))
        for topic in sorted(wanted - set(self.subscriptions)):
            pkg, sub, name = self.topics[topic].split("/")
            cls = getattr(importlib.import_module(f"{pkg}.{sub}"), name)
            latched = topic in (Topic.MAP, Topic.PLAN)
            # A lockstep stack runs as fast as its nodes, not as fast as this process takes
            # messages: under load (CPU shared with a training) a reader queue of 100 dropped
            # a third of /joint_states' 100 Hz over 3 s. RECORD_DEPTH holds 10 s of it.
            self.subscriptions[topic] = self.node.create_subscription(
                cls, topic, lambda data, t=topic: self.on_message(t, data),
                LATCHED_QOS if latched else QoSProfile(depth=RECORD_DEPTH, reliability=ReliabilityPolicy.RELIABLE),
                raw=True)

    def on_message(self, topic: str, data: bytes) -> None:
        self._send(topic, data)
        if self.scene is not None:
            for scene_topic, _, payload, _ in self.scene.update(topic, data, time.monotonic()):
                self._send(scene_topic, payload)

    def _send(self, topic: str, data: bytes) -> None:
        if self.bag is not None:
            self.bag.write(topic, data)
        if self.live is not None:
            self.live.log(topic, data, time.time_ns())


class RunTaps:
    """--record and --foxglove of one run. The scene and the live view's server come first
    (a port in use is a ValueError before any node starts); ``attach`` opens the bag and taps
    the observer; ``close`` drains what the subscriptions still hold, then closes both."""

    def __init__(self, args, world):
        self.record, port = bool(getattr(args, "record", False)), getattr(args, "foxglove", None)
        self.scene = make_scene(world) if self.record or port is not None else None
        if self.scene is not None:
            self.scene.terrain()        # the mesh (about 2 s for a cave) before any message comes
        self.live = None if port is None else open_live_view(self.scene, getattr(args, "foxglove_host", "127.0.0.1"), port)
        self.bag, self.path = None, None

    def attach(self, node: Node, path: Path) -> None:
        from cobra_viz.scene import SCENE_TOPICS
        if self.record:
            self.bag, self.path = BagRecorder(path, {**CONTRACT_TOPICS, **SCENE_TOPICS}), path
        if self.bag is not None or self.live is not None:
            ContractTap(node, self.bag, self.live, self.scene)

    def close(self, executor, quiet_s: float = 0.3, limit_s: float = 3.0) -> None:
        if self.bag is not None:
            # on a loaded machine the subscriptions lag behind the nodes: take what they still
            # hold, until nothing arrives for quiet_s
            deadline, last, quiet_since = time.monotonic() + limit_s, -1, time.monotonic()
            while executor is not None and time.monotonic() < deadline and time.monotonic() - quiet_since < quiet_s:
                executor.spin_once(timeout_sec=0.05)
                n = sum(self.bag.count.values())
                if n != last:
                    last, quiet_since = n, time.monotonic()
            self.bag.close()
            print(f"recorded {sum(self.bag.count.values())} messages on {len(self.bag.count)} topics to {self.path}",
                  flush=True)
            self.bag = None
        if self.live is not None:
            self.live.close()
            self.live = None


def make_scene(world):
    """The scene builder for this run's world, with the robot's geometry from robot.yaml."""
    from cobra_local_nav.gaits import gait_names
    from cobra_sim.params import load_robot_params
    from cobra_sim.tactile import TaxelLayout
    from cobra_viz.scene import SceneBuilder
    params = load_robot_params()
    return SceneBuilder(world, TaxelLayout.from_params(params), params.link_length, gait_names())


def open_live_view(scene, host: str, port: int):
    """The Foxglove server (cobra_viz.live); a port in use is a ValueError saying so."""
    from cobra_viz.live import LiveView
    return LiveView(LIVE_TOPICS, host=host, port=port, terrain=scene.terrain)
