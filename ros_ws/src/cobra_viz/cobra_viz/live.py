"""The live view: a Foxglove WebSocket server (the ``foxglove-sdk`` package) that carries every
contract topic and the scene (cobra_viz.scene), each as a CDR channel with its ``ros2msg``
schema, the way a ROS 2 bag carries them. Foxglove (app.foxglove.dev or the desktop app) opens
``ws://HOST:PORT``; docs/seeing_the_robot.md says how.

The server runs on its own threads (the SDK's); ``log()`` only hands bytes over. A client that
subscribes to /scene/terrain is sent the mesh again, so one that connects late sees the ground.
A port in use is a ``LiveViewError`` that names the port and what to do. Each client has a
queue of ``backlog`` messages; one that falls further behind loses messages (the SDK logs
"outbox ... full"), never the stack's time.
"""

from __future__ import annotations

import sys

from cobra_viz import schemas
from cobra_viz.scene import SCENE_TOPICS


class LiveViewError(ValueError):
    pass


class LiveView:
    def __init__(self, topics: dict[str, str], host: str = "127.0.0.1", port: int = 8765, terrain=None,
                 name: str = "cobra", backlog: int = 4096):
        try:
            import foxglove
        except ImportError as exc:       # pinned in requirements.txt: the venv is incomplete
            raise LiveViewError("the live view needs the foxglove-sdk package (pinned in requirements.txt): "
                                "run `python3 scripts/run_stack.py` once to install it, or "
                                "`.venv/bin/pip install -r requirements.txt`") from exc
        self.terrain = terrain            # a callable answering the mesh message (scene.SceneBuilder.terrain)
        self.context = foxglove.Context()
        self.channels = {}
        for topic, kind in {**topics, **SCENE_TOPICS}.items():
            schema = foxglove.Schema(name=kind, encoding="ros2msg", data=schemas.schema_text(kind).encode())
            self.channels[topic] = foxglove.Channel(topic, schema=schema, message_encoding="cdr", context=self.context)
        self.subscribers: dict[str, int] = {}
        view = self

        class Listener(foxglove.ServerListener):
            def on_subscribe(self, client, channel) -> None:
                view.subscribed(channel.topic)

            def on_unsubscribe(self, client, channel) -> None:
                view.unsubscribed(client, channel.topic)

        listener = Listener()
        self.host = host
        try:
            self.server = foxglove.start_server(name=name, host=host, port=port, context=self.context,
                                                server_listener=listener, message_backlog_size=backlog)
        except RuntimeError as exc:
            raise LiveViewError(f"--foxglove: cannot serve on {host}:{port} ({exc}); is another run or "
                                f"Foxglove bridge on that port? Give another: --foxglove PORT") from None
        self.port = self.server.port
        self.sent = 0

    @property
    def url(self) -> str:
        return f"ws://{self.host}:{self.port}"

    def log(self, topic: str, data: bytes, stamp_ns: int) -> None:
        channel = self.channels.get(topic)
        if channel is not None:
            channel.log(bytes(data), log_time=int(stamp_ns))
            self.sent += 1

    def wanted(self) -> set[str]:
        """The topics some client is subscribed to now."""
        return {t for t, n in list(self.subscribers.items()) if n > 0}

    def subscribed(self, topic: str) -> None:
        self.subscribers[topic] = self.subscribers.get(topic, 0) + 1
        if topic == "/scene/terrain" and self.terrain is not None:
            t, _, data, stamp = self.terrain()
            self.log(t, data, stamp)

    def unsubscribed(self, client, topic: str) -> None:
        self.subscribers[topic] = max(0, self.subscribers.get(topic, 0) - 1)
        print(f"foxglove: client {getattr(client, 'id', '?')} left {topic}", file=sys.stderr, flush=True)

    def close(self) -> None:
        self.server.stop()
