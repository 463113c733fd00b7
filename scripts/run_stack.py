#!/usr/bin/env python3
"""The main job: bootstrap, start the four nodes, send a goal on the cave and follow the run.

    python3 scripts/run_stack.py                          # cave 0, the default goal, lockstep
    python3 scripts/run_stack.py --goal far               # a goal across the cave
    python3 scripts/run_stack.py --goal 40 30 --policy scripted_lateral_rolling
    python3 scripts/run_stack.py --mode realtime --rtf 1
    python3 scripts/run_stack.py --serve                  # stay up; goals from /goal_pose

On a fresh clone it first bootstraps .venv, the pinned requirements and the colcon build.
Then /cobra_sim, /joint_ctrl, /local_nav and /planner run as separate processes (launch is not
available here), each with its package's config/*.yaml and the overrides given here, with
ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST and a ROS_DOMAIN_ID of the run's own. A progress line
shows the waypoint, the distance to the goal, the sim time and the achieved real-time factor.
The run stops at the goal, at --timeout (wall s) or --sim-time (sim s), or on Ctrl-C, and
writes to --out (default out/runs/<time>): summary.json, trajectory.csv, run.png (the cave,
the plan and the CoM path), the nodes' logs and, with --record, bag/ (rosbag2, MCAP, with the
3D scene). --foxglove serves the same topics and scene live to Foxglove (docs/seeing_the_robot.md). Exit status 0 means the goal was reached.
The trajectory is written as the run goes, and summary.json says "interrupted" until the run
ends, so a killed run leaves both readable. The nodes die with run_stack.py, even on SIGKILL
(cobra_bringup.stack_processes); --restart-policy restart starts a crashed /local_nav or /planner again.
A stalled lockstep stack (a node waiting past its lockstep_warn_after) shows "stalled: waiting
for X" on the progress line, and summary.json counts the stalls and their wall time.

--serve keeps the stack up until Ctrl-C or SIGTERM (no --timeout unless given) and takes goals
from /goal_pose, from `ros2 topic pub` or a node of the user's own. Each goal's outcome is on
/navigation/status and a line of goals.jsonl in the run folder: a goal that is reached, fails
(in a wall, out of the map, unreachable) or is replaced by the next ends, and the robot holds;
a malformed one (not finite, not in the "map" frame) is refused and the current goal stays.
The stack never ends on a goal; exit status 0 means it was stopped by Ctrl-C or SIGTERM.
"""

from __future__ import annotations

import argparse
import os
import signal
import sys
import time
from pathlib import Path

from _bootstrap import ROOT, bootstrap


def parse_args(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--cave-seed", type=int, default=0)
    p.add_argument("--goal", nargs="+", default=None, metavar="X Y | near | far",
                   help="goal position (m) in the cave, or 'near' (a few blocks away, the default) or 'far' "
                        "(across the cave); with --serve, a first goal (default: none)")
    p.add_argument("--serve", action="store_true",
                   help="stay up until Ctrl-C or SIGTERM and take goals from /goal_pose (see above)")
    p.add_argument("--start", nargs=2, type=float, default=None, metavar=("X", "Y"),
                   help="start CoM position (m) in the cave (default: the cave's start near its centre)")
    p.add_argument("--policy", default=None, help="local policy (default: local_nav.yaml's)")
    p.add_argument("--mode", choices=["lockstep", "realtime"], default="lockstep")
    p.add_argument("--rtf", type=float, default=1.0, help="realtime mode: real-time factor")
    p.add_argument("--timeout", type=float, default=None,
                   help="wall seconds before giving up (default 600; with --serve, none)")
    p.add_argument("--sim-time", type=float, default=None, help="stop after this much sim time (s)")
    p.add_argument("--domain-id", type=int, default=None, help="ROS_DOMAIN_ID (default: one of the run's own)")
    p.add_argument("--out", type=Path, default=None, help="run folder (default out/runs/<date-time>)")
    p.add_argument("--record", action="store_true",
                   help="write every contract topic to a rosbag2 bag (MCAP storage) in the run folder")
    p.add_argument("--foxglove", nargs="?", type=int, const=8765, default=None, metavar="PORT",
                   help="serve a live Foxglove view (every contract topic and a 3D scene) on PORT (default 8765)")
    p.add_argument("--foxglove-host", default="127.0.0.1",
                   help="address the Foxglove server binds (default 127.0.0.1, this machine only)")
    p.add_argument("--viewer", action="store_true", help="open MuJoCo's passive viewer (when a display is present)")
    p.add_argument("--restart-policy", choices=["fail", "restart"], default="fail",
                   help="a /local_nav or /planner that dies: end the run (fail) or start it again with "
                        "backoff while the robot holds (restart); a dead /cobra_sim or /joint_ctrl always ends it")
    p.add_argument("--patrol", action="store_true",
                   help="at the goal, go back to the start, and so on, until --sim-time or --timeout (an endurance run)")
    p.add_argument("--quiet", action="store_true", help="no live progress line")
    args = p.parse_args(argv)
    if args.goal is None and not args.serve:
        args.goal = ["near"]
    if args.timeout is None and not args.serve:
        args.timeout = 600.0
    if args.goal is None:                # --serve without a first goal
        pass
    elif len(args.goal) == 1 and args.goal[0] in ("near", "far"):
        args.goal = args.goal[0]
    elif len(args.goal) == 2:
        try:
            args.goal = (float(args.goal[0]), float(args.goal[1]))
        except ValueError:
            p.error(f"--goal: expected X Y in metres, 'near' or 'far', got {' '.join(args.goal)}")
    else:
        p.error(f"--goal: expected X Y in metres, 'near' or 'far', got {' '.join(args.goal)}")
    if args.domain_id is not None and not 0 <= args.domain_id <= 101:
        p.error("--domain-id: expected 0..101")
    if args.serve and args.patrol:
        p.error("--serve takes its goals from /goal_pose: --patrol is for a run without it")
    if not (args.rtf > 0 and (args.timeout is None or args.timeout > 0)):           # (also refuses nan)
        p.error("--rtf and --timeout must be positive")
    if args.sim_time is not None and not args.sim_time > 0:
        p.error("--sim-time must be positive")
    if args.foxglove is not None and not 0 <= args.foxglove <= 65535:
        p.error("--foxglove: expected a port 0..65535")
    if args.cave_seed < 0:
        p.error("--cave-seed: expected a non-negative integer")
    return p, args


def main(argv=None) -> int:
    parser, args = parse_args(argv)
    bootstrap()
    from cobra_bringup.stack_runner import StackRun       # imported after the bootstrap: it needs rclpy
    os.environ.setdefault("ROS_DOMAIN_ID", str(args.domain_id if args.domain_id is not None
                                                 else 1 + os.getpid() % 100))
    if args.domain_id is not None:
        os.environ["ROS_DOMAIN_ID"] = str(args.domain_id)
    out = args.out or ROOT / "out" / "runs" / time.strftime("%Y%m%d-%H%M%S")
    try:
        run = StackRun(args, out)
    except ValueError as exc:
        parser.error(str(exc))
    signal.signal(signal.SIGTERM, lambda *_: run.request_stop("SIGTERM"))
    signal.signal(signal.SIGINT, lambda *_: run.request_stop("Ctrl-C"))
    return run.run()


if __name__ == "__main__":
    sys.exit(main())
