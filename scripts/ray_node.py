#!/usr/bin/env python3
"""Start Ray on this machine, as the head of a training cluster or as a node that joins one
(README "Training on a cluster"). It bootstraps .venv with the pinned requirements first, so
on a fresh clone it is the one command a machine needs:

    python3 scripts/ray_node.py head --host 10.0.0.5                    # the learner's machine
    python3 scripts/ray_node.py join 10.0.0.5:6379 --host 10.0.0.6 --cpus 16 --resource cobra_rollout
    python3 scripts/train.py gaits --terrain T3 --workers 30 --address 10.0.0.5:6379 \\
        --worker-resource cobra_rollout                                   # on the head

The cluster uses Ray's token authentication. The head makes a token if it has none
(~/.ray/auth_token); copy that file to each node and to the machine that runs train.py, or
export RAY_AUTH_TOKEN=<its contents> there. Ray starts with the workspace off its paths: its
workers run the code that each job ships (cobra_local_nav.learning.cluster). `ray stop` ends
Ray on a machine. --host defaults to 127.0.0.1: a head on this machine alone (Ray on loopback
takes no other node).
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
from pathlib import Path

from _bootstrap import bootstrap


def parse(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="role", required=True)
    head = sub.add_parser("head", help="start the head (GCS) of a new cluster")
    head.add_argument("--port", type=int, default=6379, help="the head's port (default 6379)")
    join = sub.add_parser("join", help="join the cluster whose head is at HOST:PORT")
    join.add_argument("address", help="HOST:PORT of the head")
    for q in (head, join):
        q.add_argument("--host", default="127.0.0.1", help="this machine's address on the cluster's network")
        q.add_argument("--cpus", type=int, help="CPUs Ray may use here (default: all)")
        q.add_argument("--resource", metavar="NAME",
                       help="offer the custom resource NAME, one unit per CPU (train.py --worker-resource NAME)")
        q.add_argument("--block", action="store_true", help="stay in the foreground until Ctrl-C")
    args = p.parse_args(argv)
    if args.role == "head" and not 0 < args.port < 65536:
        p.error(f"--port must be in 1..65535, got {args.port}")
    if args.role == "join" and not re.fullmatch(r"[\w.\-]+:\d{1,5}", args.address):
        p.error(f"address: expected HOST:PORT, got {args.address!r}")
    if args.role == "join" and (args.host.startswith("127.") or args.host in ("localhost", "::1")):
        p.error("join: a node joins over the network, so --host must be this machine's address on the "
                "cluster's network (a Ray on 127.0.0.1 takes no other node; on one machine, train.py "
                "--workers N needs no cluster)")
    if args.cpus is not None and args.cpus < 1:
        p.error("--cpus must be >= 1")
    if args.resource is not None and not re.fullmatch(r"[A-Za-z_][\w\-]{0,63}", args.resource):
        p.error(f"--resource: a Ray resource name (letters, digits, _ and -), got {args.resource!r}")
    return args


def main(argv=None) -> int:
    args = parse(argv)
    bootstrap()
    from cobra_local_nav.learning.cluster import auth_token, node_env, ray_start_args
    ray = str(Path(sys.executable).parent / "ray")
    env = node_env(host=args.host)
    if args.role == "head" and env.get("RAY_AUTH_MODE", "token") == "token" and auth_token(env) is None:
        subprocess.run([ray, "get-auth-token", "--generate"], env=env, check=True, stdout=subprocess.DEVNULL)
        env = node_env(host=args.host)
    cpus = args.cpus or os.cpu_count()
    resources = {args.resource: cpus} if args.resource else None
    cmd = [ray, *ray_start_args(None if args.role == "head" else args.address, getattr(args, "port", 6379),
                                args.host, args.cpus, resources, args.block)]
    print("$ " + " ".join(cmd), flush=True)
    rc = subprocess.call(cmd, env=env)
    if rc == 0 and args.role == "head" and not args.block:
        print(f"head up at {args.host}:{args.port}; token: {auth_token(env) or 'none (RAY_AUTH_MODE=disabled)'}. "
              f"On each node: python3 scripts/ray_node.py join {args.host}:{args.port} --host <its address>")
    return rc


if __name__ == "__main__":
    sys.exit(main())
