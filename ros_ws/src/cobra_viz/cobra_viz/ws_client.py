"""A Foxglove WebSocket client written from the protocol specification
(github.com/foxglove/ws-protocol, docs/spec.md), not from the SDK: the tests check the server
against the protocol, not against itself; bench.py stack uses it as the subscriber whose cost
it measures. The client offers the protocol's current subprotocol
``foxglove.sdk.v1`` and its earlier name ``foxglove.websocket.v1``; the server picks.

Text frames are JSON with an ``op``: the server sends ``serverInfo`` and ``advertise`` (the
channels: id, topic, encoding, schemaName, schema, schemaEncoding); the client sends
``subscribe`` ({"id", "channelId"} pairs). A binary frame from the server starts with an
opcode byte; 0x01 is Message Data: uint32 subscription id, uint64 log time (ns), then the
payload, little-endian.
"""

from __future__ import annotations

import json
import struct
import time

from websockets.sync.client import connect

SUBPROTOCOLS = ["foxglove.sdk.v1", "foxglove.websocket.v1"]
MESSAGE_DATA = 0x01


class FoxgloveClient:
    def __init__(self, url: str, timeout: float = 10.0):
        # entered as a context manager (websockets 17 warns otherwise); close() leaves it
        self.ws = connect(url, subprotocols=SUBPROTOCOLS, open_timeout=timeout, max_size=None).__enter__()
        self.server_info = None
        self.channels: dict[int, dict] = {}          # channel id -> its advertisement
        self.subscriptions: dict[int, int] = {}      # subscription id -> channel id

    def _handle_text(self, text: str) -> None:
        msg = json.loads(text)
        if msg.get("op") == "serverInfo":
            self.server_info = msg
        elif msg.get("op") == "advertise":
            for ch in msg["channels"]:
                self.channels[ch["id"]] = ch
        elif msg.get("op") == "unadvertise":
            for cid in msg["channelIds"]:
                self.channels.pop(cid, None)

    def wait_for_channels(self, topics, timeout: float = 20.0) -> dict[str, dict]:
        """The advertisements of ``topics`` (by topic), once all have been advertised."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            by_topic = {c["topic"]: c for c in self.channels.values()}
            if all(t in by_topic for t in topics):
                return by_topic
            try:
                frame = self.ws.recv(timeout=max(0.01, deadline - time.monotonic()))
            except TimeoutError:
                break
            if isinstance(frame, str):
                self._handle_text(frame)
        raise TimeoutError(f"not advertised within {timeout} s: "
                           f"{sorted(set(topics) - {c['topic'] for c in self.channels.values()})}")

    def subscribe(self, topics) -> None:
        by_topic = {c["topic"]: c for c in self.channels.values()}
        subs = []
        for topic in topics:
            sid = len(self.subscriptions) + 1
            self.subscriptions[sid] = by_topic[topic]["id"]
            subs.append({"id": sid, "channelId": by_topic[topic]["id"]})
        self.ws.send(json.dumps({"op": "subscribe", "subscriptions": subs}))

    def messages(self, wanted: dict[str, int], timeout: float = 30.0) -> dict[str, list[tuple[int, bytes]]]:
        """At least wanted[topic] messages of each subscribed topic: (log time, payload) lists."""
        got: dict[str, list] = {t: [] for t in wanted}
        deadline = time.monotonic() + timeout
        while any(len(got[t]) < n for t, n in wanted.items()):
            left = deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError(f"messages within {timeout} s: {({t: len(v) for t, v in got.items()})}")
            try:
                frame = self.ws.recv(timeout=left)
            except TimeoutError:
                continue
            if isinstance(frame, str):
                self._handle_text(frame)
                continue
            if frame[0] != MESSAGE_DATA:
                continue
            sid, log_time = struct.unpack_from("<IQ", frame, 1)
            topic = self.channels[self.subscriptions[sid]]["topic"]
            if topic in got:
                got[topic].append((log_time, bytes(frame[13:])))
        return got

    def subscribe_all(self) -> None:
        self.subscribe(sorted({c["topic"] for c in self.channels.values()}))

    def drain(self, seconds: float) -> int:
        """Receive (and drop) whatever comes for ``seconds``; the number of message frames."""
        n, deadline = 0, time.monotonic() + seconds
        while (left := deadline - time.monotonic()) > 0:
            try:
                frame = self.ws.recv(timeout=left)
            except TimeoutError:
                break
            if isinstance(frame, str):
                self._handle_text(frame)
            elif frame[0] == MESSAGE_DATA:
                n += 1
        return n

    def close(self) -> None:
        self.ws.__exit__(None, None, None)


# what the layout in config/foxglove_layout.json shows: a viewer's subscriptions
LAYOUT_TOPICS = ["/scene/terrain", "/scene/robot", "/scene/tf", "/scene/tactile_image", "/joint_states",
                 "/joint_targets", "/diagnostics", "/navigation/status"]


def watch(url: str, topics=LAYOUT_TOPICS, connect_timeout: float = 120.0) -> int:
    """Connect (retrying until ``connect_timeout``), subscribe to ``topics`` and receive until
    the server goes away; the number of messages received."""
    deadline = time.monotonic() + connect_timeout
    while True:
        try:
            client = FoxgloveClient(url)
            break
        except OSError:
            if time.monotonic() > deadline:
                raise
            time.sleep(0.1)
    client.wait_for_channels(topics, timeout=connect_timeout)
    client.subscribe(topics)
    n = 0
    try:
        while True:
            n += client.drain(1.0)
    except Exception:                 # the server closed the connection: the run is over
        return n


if __name__ == "__main__":            # python -m cobra_viz.ws_client ws://127.0.0.1:8765: a viewer
    import sys
    print(watch(sys.argv[1]), flush=True)
