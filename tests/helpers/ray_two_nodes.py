"""A two-node Ray cluster on loopback for tests/test_cluster.py (ray.cluster_utils.Cluster).

Run with the environment the nodes should have (the test takes the workspace off the paths,
so the rollout workers can only run code that the job ships, and sets up the token). Prints
one JSON line per event; reads commands from stdin, one per line:
  kill   remove the second node at once (its raylet and workers die, as when a machine is lost)
  add    start the second node again, with the same resources
  broken start a third node, offering the resource "broken", whose Python finds no mujoco
         (a shadow package on its PYTHONPATH raises ModuleNotFoundError): a node that lacks
         a dependency
  quit   shut the cluster down (also on end of input)
The head offers no CPUs, so that every rollout worker has to run on the second node, which
offers 2 CPUs and 2 units of the custom resource given as argv[1].
"""

import json
import os
import sys
import tempfile
from pathlib import Path

from ray.cluster_utils import Cluster


def say(**kw) -> None:
    print(json.dumps(kw), flush=True)


def main() -> int:
    resource = sys.argv[1]
    cluster = Cluster(initialize_head=True, head_node_args={"num_cpus": 0, "node_ip_address": "127.0.0.1"})

    def add():
        return cluster.add_node(num_cpus=2, resources={resource: 2}, node_ip_address="127.0.0.1")

    node = add()
    say(event="up", address=cluster.address, head=cluster.head_node.node_id, node=node.node_id)
    try:
        for line in sys.stdin:
            cmd = line.strip()
            if cmd == "kill":
                cluster.remove_node(node, allow_graceful=False)
                say(event="killed", node=node.node_id)
            elif cmd == "add":
                node = add()
                say(event="added", node=node.node_id)
            elif cmd == "broken":
                shadow = Path(tempfile.mkdtemp(prefix="no-mujoco-")) / "mujoco"
                shadow.mkdir()
                (shadow / "__init__.py").write_text(
                    "raise ModuleNotFoundError(\"No module named 'mujoco'\", name='mujoco')\n")
                os.environ["PYTHONPATH"] = str(shadow.parent)     # the raylet's workers inherit it
                try:
                    extra = cluster.add_node(num_cpus=1, resources={"broken": 1}, node_ip_address="127.0.0.1")
                finally:
                    del os.environ["PYTHONPATH"]
                say(event="broken", node=extra.node_id)
            elif cmd == "quit":
                break
    finally:
        cluster.shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
