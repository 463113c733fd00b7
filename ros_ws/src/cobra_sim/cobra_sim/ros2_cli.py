"""``ros2``: a compatible subset of ros2cli for this workspace (ros2cli is not installable here).

    ros2 topic list [-t]
    ros2 topic echo TOPIC [--once] [--field F] [--no-arr]
    ros2 topic hz TOPIC [--window N]
    ros2 topic info TOPIC [-v]
    ros2 node list
    ros2 param list NODE | get NODE NAME | set NODE NAME VALUE

Output formats and exit codes follow ros2cli's (Jazzy). echo prints YAML for any message type
and, like ros2cli, subscribes with the QoS its publishers offer (reliable and transient local
only when every publisher is). It sets ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST when unset.
"""

from __future__ import annotations

import argparse
import array
import importlib
import math
import os
import sys
import time

os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")

import rclpy  # noqa: E402
from rclpy.node import Node  # noqa: E402
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy  # noqa: E402

UNKNOWN_NODE = "_NODE_NAME_UNKNOWN_"   # what rmw reports for a node whose name has not arrived yet
DISCOVERY_WAIT = 1.5      # s to let discovery settle before listing the graph
SERVICE_WAIT = 10.0       # s for a node's parameter service to come up, and then to answer (a node
                          # that is busy in lockstep on a loaded machine answers late, not never)


def message_class(type_name: str):
    pkg, kind, name = type_name.split("/")
    return getattr(importlib.import_module(f"{pkg}.{kind}"), name)


def to_plain(value, no_arr: bool = False):
    """A message (or field) as plain Python data, in field order. With ``no_arr`` sequences
    become '<sequence type: T, length: N>', as in ros2cli."""
    if hasattr(value, "get_fields_and_field_types"):
        out = {}
        for f, kind in value.get_fields_and_field_types().items():
            v = getattr(value, f)
            if no_arr and (kind.startswith("sequence<") or kind.endswith("]")):
                inner = kind.removeprefix("sequence<").split(">")[0].split("[")[0]
                out[f] = f"<sequence type: {inner}, length: {len(v)}>"
            else:
                out[f] = to_plain(v, no_arr)
        return out
    if isinstance(value, (list, tuple, array.array)) or type(value).__name__ == "ndarray":
        return [to_plain(v, no_arr) for v in value]
    if isinstance(value, bytes):
        return list(value)
    return value


def yaml_text(data, indent: int = 0) -> str:
    """YAML in ros2cli's style (block mappings, '- ' lists, floats as repr)."""
    pad = "  " * indent
    if isinstance(data, dict):
        lines = []
        for k, v in data.items():
            if isinstance(v, dict):
                lines.append(f"{pad}{k}:" + ("" if v else " {}"))
                if v:
                    lines.append(yaml_text(v, indent + 1))
            elif isinstance(v, list):
                if not v:
                    lines.append(f"{pad}{k}: []")
                else:
                    lines.append(f"{pad}{k}:")
                    lines.append(yaml_text(v, indent))
            else:
                lines.append(f"{pad}{k}: {scalar(v)}")
        return "\n".join(lines)
    if isinstance(data, list):
        lines = []
        for v in data:
            if isinstance(v, dict):
                body = yaml_text(v, indent + 1).lstrip()
                lines.append(f"{pad}- {body}")
            else:
                lines.append(f"{pad}- {scalar(v)}")
        return "\n".join(lines)
    return pad + scalar(data)


def scalar(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        if math.isnan(v):
            return ".nan"
        if math.isinf(v):
            return ".inf" if v > 0 else "-.inf"
        return repr(v)
    if isinstance(v, str):
        return "''" if v == "" else (f"'{v}'" if any(c in v for c in ":#{}[],&*!|>'\"%@`") or v.strip() != v else v)
    return str(v)


class Cli(Node):
    def __init__(self):
        super().__init__(f"_ros2cli_{os.getpid()}", start_parameter_services=False)

    def settle(self):
        """Spin until discovery settles: at least 2 s, then the graph unchanged for 1 s and
        every endpoint's node known (at most 8 s). ros2cli keeps a daemon for this; without
        one, every call discovers anew. Node names come later than the endpoints (in each
        participant's ros_discovery_info), so an endpoint of an unnamed node means: not yet."""
        start = changed = time.monotonic()
        seen = None
        while time.monotonic() - start < 8.0:
            rclpy.spin_once(self, timeout_sec=0.05)
            graph = (sorted(self.get_topic_names_and_types()), sorted(self.get_node_names_and_namespaces()))
            if graph != seen:
                seen, changed = graph, time.monotonic()
            now = time.monotonic()
            if now - start >= 2.0 and now - changed >= 1.0 and not self.unnamed_endpoints(graph[0]):
                return

    def unnamed_endpoints(self, topics) -> bool:
        return any(info.node_name in ("", UNKNOWN_NODE)
                   for topic, _ in topics
                   for info in self.get_publishers_info_by_topic(topic) + self.get_subscriptions_info_by_topic(topic))

    def topic_types(self, topic):
        return dict(self.get_topic_names_and_types()).get(topic)

    def qos_for(self, topic) -> QoSProfile:
        infos = self.get_publishers_info_by_topic(topic)
        reliable = bool(infos) and all(i.qos_profile.reliability == ReliabilityPolicy.RELIABLE for i in infos)
        latched = bool(infos) and all(i.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL for i in infos)
        return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=10,
                          reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
                          durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE)


def wait_for_type(cli: Cli, topic: str):
    """The topic's type once a publisher of it is known (its QoS decides ours), or None."""
    types = None
    end = time.monotonic() + DISCOVERY_WAIT * 4
    while time.monotonic() < end:
        rclpy.spin_once(cli, timeout_sec=0.05)
        types = cli.topic_types(topic)
        if types is not None and cli.get_publishers_info_by_topic(topic):
            return types
    return types


def cmd_topic_list(cli, args):
    cli.settle()
    for name, types in sorted(cli.get_topic_names_and_types()):
        print(f"{name} [{', '.join(types)}]" if args.show_types else name)
    return 0


def cmd_topic_info(cli, args):
    cli.settle()
    types = cli.topic_types(args.topic)
    if types is None:
        print(f"Unknown topic '{args.topic}'", file=sys.stderr)
        return 1
    pubs, subs = cli.get_publishers_info_by_topic(args.topic), cli.get_subscriptions_info_by_topic(args.topic)
    print(f"Type: {', '.join(types)}")
    for title, infos in (("Publisher", pubs), ("Subscription", subs)):
        print(f"{title} count: {len(infos)}")
        if args.verbose:
            for i in infos:
                q = i.qos_profile
                print(f"\nNode name: {i.node_name}\nNode namespace: {i.node_namespace}\nTopic type: {i.topic_type}"
                      f"\nEndpoint type: {i.endpoint_type.name}\nQoS profile:\n  Reliability: {q.reliability.name}"
                      f"\n  History (Depth): {q.history.name} ({q.depth})\n  Durability: {q.durability.name}")
        if args.verbose:
            print()
    return 0


def cmd_topic_echo(cli, args):
    types = wait_for_type(cli, args.topic)
    if types is None:
        print(f"WARNING: topic [{args.topic}] does not appear to be published yet\n"
              f"Could not determine the type for the passed topic", file=sys.stderr)
        return 1
    cls = message_class(types[0])
    done = []

    def on_msg(msg):
        data = to_plain(msg, args.no_arr)
        for part in (args.field.split(".") if args.field else []):
            data = data[part] if isinstance(data, dict) else data[int(part)]
        print(yaml_text(data) if isinstance(data, (dict, list)) else scalar(data))
        print("---", flush=True)
        done.append(1)

    cli.create_subscription(cls, args.topic, on_msg, cli.qos_for(args.topic))
    while rclpy.ok() and not (args.once and done):
        rclpy.spin_once(cli, timeout_sec=0.1)
    return 0


def cmd_topic_hz(cli, args):
    types = wait_for_type(cli, args.topic)
    if types is None:
        print(f"WARNING: topic [{args.topic}] does not appear to be published yet", file=sys.stderr)
        return 1
    stamps = []
    cli.create_subscription(message_class(types[0]), args.topic, lambda m: stamps.append(time.monotonic()),
                            cli.qos_for(args.topic))
    last = time.monotonic()
    end = time.monotonic() + args.duration if args.duration else math.inf
    while rclpy.ok() and time.monotonic() < end:
        rclpy.spin_once(cli, timeout_sec=0.05)
        if time.monotonic() - last >= 1.0 and len(stamps) > 1:
            last = time.monotonic()
            window = stamps[-(args.window + 1):]
            dts = [b - a for a, b in zip(window, window[1:])]
            mean = sum(dts) / len(dts)
            std = math.sqrt(sum((d - mean) ** 2 for d in dts) / len(dts))
            print(f"average rate: {1.0 / mean:.3f}\n\tmin: {min(dts):.3f}s max: {max(dts):.3f}s "
                  f"std dev: {std:.5f}s window: {len(window)}", flush=True)
    return 0


def cmd_node_list(cli, args):
    cli.settle()
    names = sorted({(ns.rstrip("/") + "/" + n) for n, ns in cli.get_node_names_and_namespaces()
                    if not n.startswith("_ros2cli")})
    print("\n".join(names))
    return 0


class NoAnswer(RuntimeError):
    """A service that is there but did not answer in time (a busy or stalled node)."""


def call(cli, srv_type, name, request, timeout=SERVICE_WAIT):
    """The service's response; None when no such service comes up within ``timeout`` s (no such
    node); NoAnswer when it is there but its answer does not come within ``timeout`` s."""
    client = cli.create_client(srv_type, name)
    if not client.wait_for_service(timeout_sec=timeout):
        return None
    future = client.call_async(request)
    end = time.monotonic() + timeout
    while not future.done() and time.monotonic() < end:
        rclpy.spin_once(cli, timeout_sec=0.05)
    if not future.done():
        raise NoAnswer(f"{name} is there but did not answer within {timeout:.0f} s (the node is busy or stalled)")
    return future.result()


def cmd_param(cli, args):
    from rcl_interfaces.msg import Parameter, ParameterType, ParameterValue
    from rcl_interfaces.srv import GetParameters, ListParameters, SetParameters
    node = args.node if args.node.startswith("/") else "/" + args.node
    if args.verb == "list":
        res = call(cli, ListParameters, f"{node}/list_parameters", ListParameters.Request())
        if res is None:
            print(f"Node not found: {node}", file=sys.stderr)
            return 1
        print(f"{node}:")
        for name in sorted(res.result.names):
            print(f"  {name}")
        return 0
    if args.verb == "get":
        res = call(cli, GetParameters, f"{node}/get_parameters", GetParameters.Request(names=[args.name]))
        if res is None:
            print(f"Node not found: {node}", file=sys.stderr)
            return 1
        v = res.values[0]
        labels = {ParameterType.PARAMETER_BOOL: ("Boolean", v.bool_value),
                  ParameterType.PARAMETER_INTEGER: ("Integer", v.integer_value),
                  ParameterType.PARAMETER_DOUBLE: ("Double", v.double_value),
                  ParameterType.PARAMETER_STRING: ("String", v.string_value),
                  ParameterType.PARAMETER_DOUBLE_ARRAY: ("Double array", list(v.double_array_value)),
                  ParameterType.PARAMETER_INTEGER_ARRAY: ("Integer array", list(v.integer_array_value)),
                  ParameterType.PARAMETER_STRING_ARRAY: ("String array", list(v.string_array_value)),
                  ParameterType.PARAMETER_BOOL_ARRAY: ("Boolean array", list(v.bool_array_value))}
        if v.type == ParameterType.PARAMETER_NOT_SET:
            print("Parameter not set.")
            return 1
        label, value = labels[v.type]
        print(f"{label} value is: {value}")
        return 0
    # set: the value is parsed as YAML, as ros2cli does
    import yaml
    parsed = yaml.safe_load(args.value)
    value = ParameterValue()
    if isinstance(parsed, bool):
        value.type, value.bool_value = ParameterType.PARAMETER_BOOL, parsed
    elif isinstance(parsed, int):
        value.type, value.integer_value = ParameterType.PARAMETER_INTEGER, parsed
    elif isinstance(parsed, float):
        value.type, value.double_value = ParameterType.PARAMETER_DOUBLE, parsed
    elif isinstance(parsed, list) and parsed and all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in parsed):
        value.type, value.double_array_value = ParameterType.PARAMETER_DOUBLE_ARRAY, [float(x) for x in parsed]
    else:
        value.type, value.string_value = ParameterType.PARAMETER_STRING, str(args.value)
    res = call(cli, SetParameters, f"{node}/set_parameters",
               SetParameters.Request(parameters=[Parameter(name=args.name, value=value)]))
    if res is None:
        print(f"Node not found: {node}", file=sys.stderr)
        return 1
    result = res.results[0]
    if result.successful:
        print("Set parameter successful")
        return 0
    print(f"Setting parameter failed: {result.reason}")
    return 1


def build_parser():
    p = argparse.ArgumentParser(prog="ros2", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="command", required=True)
    topic = sub.add_parser("topic").add_subparsers(dest="verb", required=True)
    t = topic.add_parser("list")
    t.add_argument("-t", "--show-types", action="store_true")
    t.set_defaults(func=cmd_topic_list)
    t = topic.add_parser("echo")
    t.add_argument("topic")
    t.add_argument("--once", action="store_true")
    t.add_argument("--field", default=None)
    t.add_argument("--no-arr", action="store_true")
    t.set_defaults(func=cmd_topic_echo)
    t = topic.add_parser("hz")
    t.add_argument("topic")
    t.add_argument("--window", "-w", type=int, default=10000)
    t.add_argument("--duration", type=float, default=None, help="(this subset) stop after this many seconds")
    t.set_defaults(func=cmd_topic_hz)
    t = topic.add_parser("info")
    t.add_argument("topic")
    t.add_argument("-v", "--verbose", action="store_true")
    t.set_defaults(func=cmd_topic_info)
    node = sub.add_parser("node").add_subparsers(dest="verb", required=True)
    node.add_parser("list").set_defaults(func=cmd_node_list)
    param = sub.add_parser("param").add_subparsers(dest="verb", required=True)
    for verb, extra in (("list", []), ("get", ["name"]), ("set", ["name", "value"])):
        q = param.add_parser(verb)
        q.add_argument("node")
        for e in extra:
            q.add_argument(e)
        q.set_defaults(func=cmd_param)
    return p


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    rclpy.init()
    cli = Cli()
    try:
        return args.func(cli, args)
    except NoAnswer as exc:
        print(exc, file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        return 0
    finally:
        cli.destroy_node()
        rclpy.try_shutdown()


if __name__ == "__main__":
    sys.exit(main())
