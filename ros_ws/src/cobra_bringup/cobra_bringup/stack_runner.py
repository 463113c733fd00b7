"""The process supervisor and observer behind scripts/run_stack.py: StackRun starts the four
nodes (the installed executables, found through the ament index), sends the goal and follows
the run into its run folder."""

from __future__ import annotations

import csv
import json
import math
import os
import sys
import time
from pathlib import Path

import numpy as np
import rclpy
import yaml
from ament_index_python.packages import get_package_prefix
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry, Path as PathMsg
from rclpy.node import Node
from rclpy.qos import QoSProfile
from std_msgs.msg import UInt8MultiArray

from cobra_common.contract import Topic, yaw_of
from cobra_common.share import share_file
from cobra_common.health_ros import Health
from cobra_common.msg_checks import StampGate, finite_values
from cobra_common.tick_sync import stamp_ns
from cobra_common.spin_ros import LATCHED_QOS, TICK_QOS, executor_kind, make_executor
from cobra_bringup.stack_processes import NodeProcesses
from cobra_bringup.stack_recorder import CONTRACT_TOPICS, RunTaps  # noqa: F401  (CONTRACT_TOPICS: the tests read it here)
from cobra_bringup.stack_watch import GoalBook, GoalGate, StallMeter, choose_goal

LISTEN_WAIT = 30.0               # wall s the observer waits to hear every node before it sends the goal (GoalGate)
LOCALIZATION_LOST = "214"        # cobra_planner's PlanError: not the end of a run (the sim is watched itself)
TRAJECTORY_COLUMNS = ["time", "com_x", "com_y", "com_z", "yaw", "waypoint_x", "waypoint_y", "waypoint", "gait_selection"]


# node name -> (package, executable)
NODES = {"cobra_sim": ("cobra_sim", "cobra_sim_node"),
         "joint_ctrl": ("cobra_joint_ctrl", "joint_ctrl_node"),
         "local_nav": ("cobra_local_nav", "local_nav_node"),
         "planner": ("cobra_planner", "planner_node")}


def node_parameter_files(package: str) -> list[Path]:
    """The package's config/*.yaml that hold ros__parameters (others are data files)."""
    files = []
    for path in sorted(share_file(package, "config").glob("*.yaml")):
        data = yaml.safe_load(path.read_text()) or {}
        if isinstance(data, dict) and any(isinstance(v, dict) and "ros__parameters" in v for v in data.values()):
            files.append(path)
    return files


def format_row(row: list) -> list:
    return [row[0]] + [f"{v:.12g}" if isinstance(v, float) else v for v in row[1:]]


class Observer(Node):
    def __init__(self, goals: GoalBook):
        super().__init__("run_stack", parameter_overrides=[])
        self.stalls, self.goals = StallMeter(), goals
        self.rows, self.status, self.plan, self.waypoints = [], None, [], []
        self.status_code = "0"
        self.waypoint, self.gaits, self.sim_time, self.k_of_n = None, "", 0.0, ""
        self.first_tick_wall = None
        # Guarded like the nodes' callbacks: a bad message never ends the run (cobra_common.health_ros).
        guard = Health(self).guard
        # The observer is no part of the lockstep (the sim does not wait for it), so a busy CPU
        # can starve it past TICK_QOS's 10 messages (0.5 s of sim time) and a trajectory row
        # was lost (seen, session 29): it keeps a minute of /odom instead.
        self.create_subscription(Odometry, Topic.ODOM, guard(Topic.ODOM, self.on_odom),
                                 QoSProfile(history=TICK_QOS.history, depth=1200, reliability=TICK_QOS.reliability))
        self.create_subscription(DiagnosticStatus, Topic.NAV_STATUS, guard(Topic.NAV_STATUS, self.on_status),
                                 TICK_QOS)
        self.create_subscription(PathMsg, Topic.PLAN, guard(Topic.PLAN, self.on_plan), LATCHED_QOS)
        self.create_subscription(PoseStamped, Topic.WAYPOINT, guard(Topic.WAYPOINT, self.on_waypoint), TICK_QOS)
        self.create_subscription(UInt8MultiArray, Topic.GAIT_SELECTION, guard(Topic.GAIT_SELECTION,
                                                                                     self.on_gaits), TICK_QOS)
        self.create_subscription(DiagnosticArray, Topic.DIAGNOSTICS, guard(Topic.DIAGNOSTICS, self.on_diagnostics), 50)
        self.create_subscription(PoseStamped, Topic.GOAL, guard(Topic.GOAL, self.on_goal), TICK_QOS)
        self.goal_pub = self.create_publisher(PoseStamped, Topic.GOAL, TICK_QOS)
        self.last_row_ns = -1
        self.odom_gate = StampGate(max_future_ns=60_000_000_000)   # (the observer may lag; a stray stamp is 2^30 s)
        self.trajectory = None                # a csv.writer: rows go to disk as they come

    def on_odom(self, msg):
        p = msg.pose.pose
        finite_values("/odom", x=p.position.x, y=p.position.y, z=p.position.z,
                      qz=p.orientation.z, qw=p.orientation.w)
        # (stamps from the sim only go forward, and never a minute past the last one: a stray
        # one would end a --sim-time run or write a row out of time)
        ns = self.odom_gate.check("/odom", stamp_ns(msg.header.stamp), self.odom_gate.newest.get("/odom", 0))
        t = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
        if t > 0 and self.first_tick_wall is None:
            self.first_tick_wall, self.first_sim_time = time.monotonic(), t
        self.sim_time = t
        p, q = msg.pose.pose.position, msg.pose.pose.orientation
        yaw = yaw_of(q)
        if ns % 100_000_000 == 0 and (not self.rows or ns > self.last_row_ns):   # 10 Hz of sim time
            self.last_row_ns = ns
            w = self.waypoint or (math.nan, math.nan)
            self.rows.append([f"{t:.2f}", p.x, p.y, p.z, yaw, w[0], w[1], self.k_of_n, self.gaits])
            if self.trajectory is not None:
                self.trajectory.writerow(format_row(self.rows[-1]))
        self.pose = (p.x, p.y)

    def on_diagnostics(self, msg):
        for s in msg.status:
            self.stalls.update(s.name, s.level[0] if isinstance(s.level, bytes) else s.level, s.message)

    def on_goal(self, msg):
        p, q = msg.pose.position, msg.pose.orientation
        self.goals.goal(p.x, p.y, msg.header.frame_id, (p.x, p.y, q.z, q.w), self.sim_time)

    def on_status(self, msg):
        self.status = msg
        values = {kv.key: kv.value for kv in msg.values}
        try:
            about = (float(values["goal_x"]), float(values["goal_y"]))
        except (KeyError, ValueError):
            about = None
        closed = self.goals.status(msg.level[0] if isinstance(msg.level, bytes) else msg.level, msg.message,
                                   self.sim_time, about)
        if closed is not None and closed["outcome"] != "reached":
            print(f"\ngoal ({closed['goal'][0]:.1f}, {closed['goal'][1]:.1f}): {closed['reason']}", flush=True)
        self.status_code = values.get("error_code", "0")
        self.k_of_n = values.get("progress", self.k_of_n)

    def on_plan(self, msg):
        self.plan = [(p.pose.position.x, p.pose.position.y) for p in msg.poses]

    def on_waypoint(self, msg):
        finite_values("/waypoint", x=msg.pose.position.x, y=msg.pose.position.y)
        self.odom_gate.check("/waypoint", stamp_ns(msg.header.stamp), self.odom_gate.newest.get("/odom", 0))
        self.waypoint = (msg.pose.position.x, msg.pose.position.y)
        if not self.waypoints or self.waypoints[-1] != self.waypoint:
            self.waypoints.append(self.waypoint)

    def on_gaits(self, msg):
        self.gaits = " ".join(str(v) for v in msg.data)

    def unheard(self) -> list[str]:
        """The topics this node subscribes to (the observer's, and the bag's taps) that no
        publisher is matched on yet: every node creates its publishers as it starts."""
        return sorted({s.topic_name for s in self.subscriptions if s.get_publisher_count() == 0})

    def send_goal(self, x, y):
        goal = PoseStamped()
        goal.header.frame_id = "map"
        goal.pose.position.x, goal.pose.position.y = float(x), float(y)
        goal.pose.orientation.w = 1.0
        self.goal_pub.publish(goal)


class StackRun:
    def __init__(self, args, out: Path):
        from cobra_sim.worlds import make_cave
        self.args, self.out = args, Path(out)
        self.world = make_cave(args.cave_seed)
        start = getattr(args, "start", None)
        if start is not None and (not self.world.contains(*start) or self.world.blocks[self.world.block_of(*start)] != 0):
            raise ValueError(f"--start: {tuple(start)} is not in a free block of cave {args.cave_seed}")
        self.serve = bool(getattr(args, "serve", False))
        # --serve: goals come from /goal_pose (a first one from --goal, if given)
        self.goal = None if args.goal is None else choose_goal(self.world, args.goal, start)
        self.other_end = tuple(start) if start is not None else self.world.default_start()   # --patrol
        self.legs, self.leg_switched = 0, -1e9
        if self.goal is not None and self.world.blocks[self.world.block_of(*self.goal)] != 0:
            raise ValueError(f"--goal: {self.goal} lies in a wall block of cave {args.cave_seed}")
        self.out.mkdir(parents=True, exist_ok=True)
        (self.out / "logs").mkdir(exist_ok=True)
        self.nodes: NodeProcesses | None = None
        self.taps = RunTaps(args, self.world)        # --record, --foxglove (a port in use: ValueError)
        self.stop_reason = None
        self.wall_start = time.monotonic()

    # ---------------------------------------------------------------- processes
    def start_nodes(self) -> None:
        a = self.args
        overrides = {"cobra_sim": {"cave_seed": a.cave_seed, "mode": a.mode, "real_time_factor": a.rtf,
                                   "world": "cave"},
                     "joint_ctrl": {"lockstep": a.mode == "lockstep", "use_sim_time": True},
                     "local_nav": {"lockstep": a.mode == "lockstep", "use_sim_time": True},
                     "planner": {"use_sim_time": True}}
        if a.policy:
            overrides["local_nav"]["policy"] = a.policy
        if getattr(a, "start", None) is not None:
            overrides["cobra_sim"].update(start_x=float(a.start[0]), start_y=float(a.start[1]))
        if getattr(a, "viewer", False):
            overrides["cobra_sim"]["viewer"] = True
        commands = {}
        for name, (package, exe) in NODES.items():
            cmd = [str(Path(get_package_prefix(package)) / "lib" / package / exe), "--ros-args"]
            for f in node_parameter_files(package):
                cmd += ["--params-file", str(f)]
            for k, v in overrides[name].items():
                cmd += ["-p", f"{k}:={str(v).lower() if isinstance(v, bool) else v}"]
            commands[name] = cmd
        self.nodes = NodeProcesses(commands, self.out / "logs", getattr(a, "restart_policy", "fail"))
        self.nodes.start_all()

    def last_log_lines(self, name: str, n: int = 15) -> str:
        lines = (self.out / "logs" / f"{name}.log").read_text(errors="replace").splitlines()
        return "\n".join("    " + line for line in lines[-n:])

    def sim_stats(self) -> dict | None:
        for line in (self.out / "logs" / "cobra_sim.log").read_text(errors="replace").splitlines():
            if "STACK_STATS " in line:
                return json.loads(line.split("STACK_STATS ", 1)[1])
        return None

    def request_stop(self, why: str) -> None:
        self.stop_reason = self.stop_reason or why

    # ---------------------------------------------------------------- the run
    def run(self) -> int:
        # Our own signal handling (run_stack.py): rclpy's would shut the context down under us
        # and leave the children running.
        rclpy.init(signal_handler_options=rclpy.signals.SignalHandlerOptions.NO)
        self.obs = Observer(GoalBook(self.out / "goals.jsonl" if self.serve else None))
        self.taps.attach(self.obs, self.out / "bag")
        # The nodes' executor (cobra_common.spin_ros): with --record this process takes
        # every message of every contract topic, which only the EventsExecutor keeps up with.
        self.executor = make_executor(executor_kind())
        self.executor.add_node(self.obs)
        goal = "goals from /goal_pose" if self.goal is None else f"goal ({self.goal[0]:.1f}, {self.goal[1]:.1f})"
        print(f"run folder {self.out}; ROS_DOMAIN_ID={os.environ['ROS_DOMAIN_ID']}; cave {self.args.cave_seed}, "
              f"{goal}{'; serving until Ctrl-C or SIGTERM' if self.serve else ''}", flush=True)
        if self.taps.live is not None:
            print(f"foxglove: live view on {self.taps.live.url} (open it in Foxglove: docs/seeing_the_robot.md)", flush=True)
        self.open_outputs()
        try:
            self.start_nodes()
            self.follow()
        except KeyboardInterrupt:
            self.request_stop("Ctrl-C")
        except Exception as exc:          # whatever happens, the children are stopped
            self.request_stop(f"run_stack failed: {exc!r}")
        return self.finish()

    def follow(self) -> None:
        self.wall_start = time.monotonic()
        gate = GoalGate(self.wall_start, listen_wait=LISTEN_WAIT)
        last_print, last_save = 0.0, time.monotonic()
        while self.stop_reason is None:
            self.executor.spin_once(timeout_sec=0.05)
            now = time.monotonic()
            status = self.obs.status
            ready = self.obs.count_publishers("/odom") > 0 and self.obs.count_subscribers("/goal_pose") > 0
            waiting = self.goal is not None and (
                status is None or status.message.startswith(("waiting", "planning: waiting")))
            send, warning = gate.update(now, ready, self.obs.unheard() if ready else [], waiting)
            if warning:
                print(f"run_stack: {warning}", flush=True)
            if send:
                self.obs.send_goal(*self.goal)
            dead = self.nodes.poll()
            self.obs.stalls.tick(now, active=self.obs.first_tick_wall is not None)
            if dead:
                self.request_stop(f"/{dead[0]} died (exit {dead[1]})")
            elif self.serve:
                pass                             # goals end (goals.jsonl), the stack does not
            elif status is not None and status.message == "goal reached" and now - self.leg_switched > 3.0:
                self.legs += 1
                if getattr(self.args, "patrol", False):
                    self.goal, self.other_end = self.other_end, self.goal
                    self.leg_switched = now
                    self.obs.send_goal(*self.goal)
                    print(f"\nleg {self.legs} done at t={self.obs.sim_time:.1f} s; patrolling back to "
                          f"({self.goal[0]:.1f}, {self.goal[1]:.1f})", flush=True)
                else:
                    self.request_stop("goal reached")
            elif status is not None and status.level == DiagnosticStatus.ERROR \
                    and self.obs.status_code != LOCALIZATION_LOST:
                self.request_stop(f"planner: {status.message}")
            elif self.args.timeout is not None and now - self.wall_start > self.args.timeout:
                self.request_stop(f"timeout after {self.args.timeout:.0f} s")
            elif self.args.sim_time is not None and self.obs.sim_time >= self.args.sim_time:
                self.request_stop(f"sim time limit {self.args.sim_time:.0f} s")
            if now - last_save > 2.0:            # what a killed run leaves behind
                last_save = now
                self.flush_outputs()
            if not self.args.quiet and now - last_print > 0.5:
                last_print = now
                print("\r" + self.progress_line(), end="", flush=True)

    def mean_rtf(self) -> float:
        if self.obs.first_tick_wall is None:
            return 0.0
        return (self.obs.sim_time - self.obs.first_sim_time) / max(time.monotonic() - self.obs.first_tick_wall, 1e-9)

    def progress_line(self) -> str:
        o = self.obs
        pose = getattr(o, "pose", None)
        goal = o.goals.current["goal"] if self.serve and o.goals.current else None if self.serve else self.goal
        d = math.hypot(goal[0] - pose[0], goal[1] - pose[1]) if pose and goal else math.nan
        stalled = o.stalls.stalled() if o.first_tick_wall is not None else None
        pace = f"stalled: {stalled}" if stalled else f"RTF {self.mean_rtf():5.2f}"
        status = o.status.message if o.status else "starting"
        if self.serve and o.goals.current is None:
            status = f"idle, waiting for a goal on /goal_pose; last: {status}"
        return (f"waypoint {o.k_of_n or '-':>7}  goal in {d:6.1f} m  sim {o.sim_time:7.1f} s  "
                f"{pace}  [{status}]   ")

    def finish(self) -> int:
        reason = self.stop_reason or "stopped"
        rtf = self.mean_rtf() if hasattr(self, "obs") else 0.0
        dead = self.nodes.dead() if self.nodes else None
        self.cpu = self.nodes.cpu_percent() if self.nodes else {}
        if self.nodes:
            self.nodes.stop_all()
        print(f"\n{reason}", flush=True)
        if dead and reason.startswith(f"/{dead[0]}"):
            print(f"last lines of /{dead[0]}:\n{self.last_log_lines(dead[0])}", file=sys.stderr, flush=True)
        # A patrol ends on a limit: it succeeded if it completed a leg and no node died.
        success = reason == "goal reached" or (getattr(self.args, "patrol", False) and self.legs > 0
                                               and not reason.startswith("/")) \
            or (self.serve and reason in ("Ctrl-C", "SIGTERM"))
        if hasattr(self, "obs"):
            self.taps.close(getattr(self, "executor", None))
            self.write_outputs(success, reason, rtf)
            if hasattr(self, "executor"):
                self.executor.shutdown()
            self.obs.destroy_node()
        rclpy.try_shutdown()
        return 0 if success else 1

    # ---------------------------------------------------------------- the run folder
    def open_outputs(self) -> None:
        """trajectory.csv is written row by row (flushed every 2 s); summary.json says
        "interrupted" until the run's end replaces it, so a killed run leaves both readable."""
        self.trajectory_file = open(self.out / "trajectory.csv", "w", newline="")
        writer = csv.writer(self.trajectory_file)
        writer.writerow(TRAJECTORY_COLUMNS)
        self.obs.trajectory = writer
        self.flush_outputs()

    def summary(self, success: bool, reason: str, rtf: float, interrupted: bool) -> dict:
        rows = self.obs.rows
        xy = np.array([[r[1], r[2]] for r in rows]) if rows else np.zeros((0, 2))
        path_m = float(np.linalg.norm(np.diff(xy, axis=0), axis=1).sum()) if len(xy) > 1 else 0.0
        a = self.args
        now = time.monotonic()
        return {"cave_seed": a.cave_seed, "goal": None if self.goal is None else list(self.goal),
                "serve": self.serve, **({"goals": self.obs.goals.summary()} if self.serve else {}),
                **self.obs.stalls.summary(now), "policy": a.policy or "default (local_nav.yaml)",
                "mode": a.mode, "success": success, "reason": reason, "interrupted": interrupted,
                "sim_time_s": round(self.obs.sim_time, 3), "wall_time_s": round(time.monotonic() - self.wall_start, 1),
                "path_m": round(path_m, 2), "mean_rtf": round(rtf, 3), "ros_domain_id": int(os.environ["ROS_DOMAIN_ID"]),
                "restart_policy": getattr(a, "restart_policy", "fail"), "legs": self.legs,
                "node_exits": self.nodes.deaths if self.nodes else [],
                "cpu_percent": getattr(self, "cpu", {}), "sim_stats": None if interrupted else self.sim_stats()}

    def write_summary(self, summary: dict) -> None:
        tmp = self.out / "summary.json.tmp"
        tmp.write_text(json.dumps(summary, indent=2) + "\n")
        os.replace(tmp, self.out / "summary.json")         # never a half-written summary

    def flush_outputs(self) -> None:
        self.trajectory_file.flush()
        self.write_summary(self.summary(False, "interrupted: run_stack.py ended before the run did "
                                               "(this summary was written while it ran)", self.mean_rtf(), True))

    def write_outputs(self, success: bool, reason: str, rtf: float) -> None:
        self.trajectory_file.close()
        self.write_summary(self.summary(success, reason, rtf, False))
        rows = self.obs.rows
        self.draw(np.array([[r[1], r[2]] for r in rows]) if rows else np.zeros((0, 2)))
        print(f"wrote {self.out}/summary.json, trajectory.csv, run.png", flush=True)

    def draw(self, xy: np.ndarray) -> None:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        world = self.world
        sx, sy = world.size
        fig, ax = plt.subplots(figsize=(11, 7.5))
        ax.imshow(world.heights, origin="lower", cmap="gray_r", extent=(0, sx, 0, sy), alpha=0.9)
        if self.obs.plan:
            plan = np.array(self.obs.plan)
            ax.plot(plan[:, 0], plan[:, 1], "--", color="tab:blue", lw=1, label="plan (A* path)")
        if self.obs.waypoints:
            wps = np.array(self.obs.waypoints)
            ax.plot(wps[:, 0], wps[:, 1], "o", color="tab:blue", ms=4, label="waypoints")
        if len(xy):
            ax.plot(xy[:, 0], xy[:, 1], "-", color="tab:red", lw=1.5, label="CoM trajectory")
            ax.plot(*xy[0], "wo", mec="k", label="start")
        goals = [g["goal"] for g in self.obs.goals.closed if g["outcome"] != "refused"] if self.serve else [self.goal]
        for i, g in enumerate(goals):
            ax.plot(*g, "*", color="gold", ms=16, mec="k", label="goal" if i == 0 else None)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_title(f"cave {self.args.cave_seed}: {self.stop_reason}")
        ax.legend(loc="upper right", fontsize=8)
        fig.tight_layout()
        fig.savefig(self.out / "run.png", dpi=100)
        plt.close(fig)
