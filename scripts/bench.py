#!/usr/bin/env python3
"""Benchmarks, measured side by side in one run and printed as ratios.

    python3 scripts/bench.py sim            # simulator speed table (README "Simulator speed")
    python3 scripts/bench.py sim --json     # the same figures as JSON
    python3 scripts/bench.py gaits          # speed of each scripted gait (README "Joint control and gaits")
    python3 scripts/bench.py stack          # the ROS 2 stack (README "The ROS 2 stack")
    python3 scripts/bench.py planner        # A* across five caves (README "Planner")
    python3 scripts/bench.py train          # rollout workers, learner, weight sync (README "Learning")

``sim`` measures the real-time factor (simulated s per wall s, one core) of physics + PID +
tactile skin with 0, 50, 100, 150, 200 and 207 taxels on a curriculum terrain and on a full
cave, next to the same robot carrying 207 MuJoCo <touch> site sensors, and the Gymnasium
env's wall time per simulated second over that of bare mj_step on the same states.
The RTF configurations all drive the same scripted sidewinding gait; the CPG targets are
computed before timing, so only physics + PID + tactile are timed. The env overhead is taken
over the four scripted gaits, which load the contact solver differently (sidewinding lifts the
body, rolling keeps it down), and is also reported per gait. Configurations are interleaved
round-robin ``--repeats`` times and the median is reported.
"""

from __future__ import annotations

import argparse
import json
import re
import sys

from _bootstrap import bootstrap


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="what", required=True)
    sim = sub.add_parser("sim", help="simulator speed with and without the tactile skin")
    sim.add_argument("--json", action="store_true", help="print the figures as JSON")
    sim.add_argument("--seconds", type=float, default=10.0, help="simulated seconds per measurement")
    sim.add_argument("--repeats", type=int, default=5, help="interleaved repeats (median reported)")
    sim.add_argument("--terrain", default="T2", help="curriculum terrain preset")
    gaits = sub.add_parser("gaits", help="speed of each scripted gait on flat ground and T1-T8")
    gaits.add_argument("--json", action="store_true", help="print the figures as JSON")
    gaits.add_argument("--seconds", type=float, default=10.0, help="simulated seconds per run")
    gaits.add_argument("--seed", type=int, default=0, help="terrain seed")
    stack = sub.add_parser("stack", help="the ROS 2 stack: lockstep RTF, realtime deadlines, CPU per node")
    stack.add_argument("--json", action="store_true", help="print the figures as JSON")
    stack.add_argument("--seconds", type=float, default=20.0, help="simulated seconds per mode")
    planner = sub.add_parser("planner", help="A* across five caves, beside a heapq Dijkstra")
    planner.add_argument("--json", action="store_true", help="print the figures as JSON")
    planner.add_argument("--repeats", type=int, default=5, help="timed repeats (median reported)")
    train = sub.add_parser("train", help="rollout workers' env steps/s, learner updates/s beside SB3, weight sync")
    train.add_argument("--json", action="store_true", help="print the figures as JSON")
    train.add_argument("--seconds", type=float, default=20.0, help="seconds of collection per configuration")
    train.add_argument("--updates", type=int, default=300, help="gradient steps timed per learner")
    train.add_argument("--repeats", type=int, default=10, help="weight syncs timed (median reported)")
    train.add_argument("--address", help="HOST:PORT of an existing Ray cluster: its steps/s and weight sync too")
    train.add_argument("--cluster-workers", type=int, default=2, help="rollout workers on that cluster (default 2)")
    train.add_argument("--worker-resource", metavar="NAME", help="place them on nodes with this custom resource")
    args = parser.parse_args()
    if args.what == "gaits" and args.seconds <= 2.5:
        parser.error("--seconds must exceed 2.5 (speeds are taken after the first 2 s)")
    if not getattr(args, "seconds", 1.0) > 0:
        parser.error("--seconds must be > 0")
    if getattr(args, "repeats", 1) < 1 or getattr(args, "updates", 1) < 1:
        parser.error("--repeats and --updates must be >= 1")
    if getattr(args, "seed", 0) < 0:
        parser.error("--seed must be >= 0")
    if args.what == "train" and not 1 <= args.cluster_workers <= 256:
        parser.error("--cluster-workers must be in 1..256")
    if args.what == "train" and args.address and not re.fullmatch(r"[\w.\-]+:\d{1,5}", args.address):
        parser.error(f"--address: expected HOST:PORT, got {args.address!r}")
    bootstrap()
    from cobra_bringup.benchmarks import planner as bp, sim as bs, stack as bk, train as bt
    from cobra_local_nav.learning.cluster import ClusterError
    from cobra_sim.params import ParamError
    run, show = {"sim": (bs.bench_sim, bs.print_sim), "gaits": (bs.bench_gaits, bs.print_gaits),
                 "stack": (bk.bench_stack, bk.print_stack), "planner": (bp.bench_planner, bp.print_planner),
                 "train": (bt.bench_train, bt.print_train)}[args.what]
    import contextlib
    try:
        # --json: stdout carries the JSON alone (Ray and the stack runner print as they go)
        with contextlib.redirect_stdout(sys.stderr) if args.json else contextlib.nullcontext():
            out = run(args)
    except ParamError as exc:
        parser.error(str(exc))
    except ClusterError as exc:
        print(f"bench.py: error: {exc}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        show(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
