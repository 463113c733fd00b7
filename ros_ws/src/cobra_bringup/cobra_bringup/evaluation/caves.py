"""Cave navigation in one process, lockstep (paper Fig. 10 and 13): the ROS stack's cores
(cobra_sim.core.CobraSim, cobra_joint_ctrl.joint_ctrl.JointCtrl, cobra_local_nav.local_nav.LocalNav,
cobra_planner.navigator.Navigator), with each node's parameters from its package's config/,
stepped in the order the lockstep stack runs them. Tick k (t = k x 10 ms):

1. /cobra_sim publishes the state at t: /joint_states and /imu/data every tick, /odom every
   ``control_rate / odom_rate`` ticks, /tactile every ``control_rate / tactile_rate``;
2. /planner answers each /odom with the waypoint stamped t (Navigator.update);
3. /local_nav, at a policy tick, decides from the /odom and /waypoint stamped t, the joint
   positions at t, the IMU and the last 50 /tactile frames; every tick it integrates the CPGs
   into /joint_targets stamped t (LocalNav: the inputs handed to it by stamp, and its
   ``update()`` pairs them and answers, the same schedule the node runs);
4. /joint_ctrl answers with the PID effort toward /joint_targets(t - target_delay_ticks)
   (JointCtrl, the node's core, pairs them);
5. /cobra_sim steps the physics with that effort to t + 10 ms (SimStepper, the node's schedule).

Orientations go through the same quaternions as the messages (yaw -> (z, w) -> yaw), and the
taxel forces through the PointCloud2's float32, so the numbers the cores see are the ones the
nodes see. What /local_nav holds of /tactile at a policy tick is the one race of the ROS run (the
/tactile of tick t is published before the /waypoint it waits for, so it is there as a rule).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import yaml

FALL_SPEED = 1.0          # m/s: a CoM descending faster than this is falling (a gait moves < 0.6 m/s)
# The per-patch oracle over the shipped adaptive's library (oracle.NavPatchOracle), on a cave
# floor with patches (worlds.yaml cave.patches): a yardstick that reads the world, not a policy
ORACLES = {"oracle": "whole", "oracle_joint": "joint"}


def node_parameters(package: str, node: str, file: str) -> dict:
    """The ``ros__parameters`` of ``node`` in ``package``'s installed config/``file``."""
    from cobra_common.share import share_file
    return yaml.safe_load(open(share_file(package, "config", file)))[node]["ros__parameters"]


def msg_yaw(yaw: float) -> float:
    """A yaw as it comes out of a message: (z, w) = (sin, cos)(yaw / 2), then atan2 (yaw_of)."""
    from cobra_common.contract import yaw_from_quaternion
    z, w = float(np.sin(yaw / 2)), float(np.cos(yaw / 2))
    return yaw_from_quaternion(w, 0.0, 0.0, z)


def msg_yaw_math(yaw: float) -> float:
    """As msg_yaw, for the planner's waypoint (planner_node.pose uses math.sin / math.cos)."""
    from cobra_common.contract import yaw_from_quaternion
    z, w = math.sin(yaw / 2), math.cos(yaw / 2)
    return yaw_from_quaternion(w, 0.0, 0.0, z)


def corners(world) -> tuple[tuple[float, float], tuple[float, float]]:
    """The start and the goal of an evaluation run: the centres of the free blocks nearest to
    two opposite corners of the cave (lowest and highest row + column; the cave keeps only its
    largest connected free region, so one reaches the other)."""
    free = np.argwhere(world.blocks == 0)
    s = free.sum(1)
    return world.block_center(*free[np.argmin(s)]), world.block_center(*free[np.argmax(s)])


@dataclass
class CaveRun:
    cave_seed: int
    method: str
    goal: tuple
    success: bool = False
    reason: str = ""
    time_s: float = 0.0                     # sim s to the goal, or until the run stopped
    path_m: float = 0.0                     # CoM path length (m), over the /odom samples
    falls: int = 0                          # times the CoM fell (descended faster than FALL_SPEED)
    diverged: int = 0                       # physics divergences (the sim node resets the PID hold)
    replans: int = 0
    trajectory: list = field(default_factory=list)    # (t, x, y, z, yaw) per /odom
    selection: list = field(default_factory=list)     # (t, gait per joint) per policy step
    plan: list = field(default_factory=list)          # the first route's path [(x, y)]

    def summary(self) -> dict:
        return {"cave_seed": self.cave_seed, "method": self.method, "success": self.success,
                "time_s": round(self.time_s, 2), "path_m": round(self.path_m, 2), "falls": self.falls,
                "reason": self.reason}


class InProcessStack:
    """The four nodes' cores on one cave, stepped in lockstep (module docstring)."""

    def __init__(self, cave_seed: int, policy: str, start: tuple, goal: tuple, planner: dict | None = None):
        from cobra_joint_ctrl.joint_ctrl import JointCtrl
        from cobra_joint_ctrl.pid import JointPID, load_gains
        from cobra_local_nav.local_nav import LocalNav
        from cobra_planner.costmap import Costmap
        from cobra_planner.navigator import NavConfig, Navigator
        from cobra_sim.core import CobraSim
        from cobra_sim.stepper import SimStepper
        from cobra_sim.params import load_robot_params
        from cobra_sim.worlds import make_world
        sim_p = node_parameters("cobra_sim", "cobra_sim", "cobra_sim.yaml")
        params = load_robot_params().with_overrides(simulation={
            k: sim_p[k] for k in ("physics_dt", "control_rate", "tactile_rate")})
        self.world = make_world("cave", "T1", cave_seed)
        self.sim = CobraSim(self.world, params)
        self.cave_seed, self.policy_name = cave_seed, policy
        self.sim.reset(float(start[0]), float(start[1]), 0.0)
        self.tick_ns = int(round(self.sim.control_dt * 1e9))
        nav_p = {**node_parameters("cobra_planner", "planner", "planner.yaml"), **(planner or {})}
        self.nav = Navigator(NavConfig(**nav_p))
        grid = self.world.traversability_grid()
        self.nav.set_map(Costmap.from_occupancy(grid["resolution"], grid["origin"], grid["width"],
                                                grid["height"], np.asarray(grid["data"]).ravel()))
        self.goal = goal
        ln_p = node_parameters("cobra_local_nav", "local_nav", "local_nav.yaml")
        self.core = LocalNav("adaptive" if policy in ORACLES else policy, ln_p["joint_range"], self.sim.control_dt,
                             ln_p["policy_period"])
        if policy in ORACLES:
            from types import SimpleNamespace
            from cobra_local_nav.learning.oracle import NavPatchOracle
            if self.world.patches is None:
                raise ValueError(f"{policy}: cave {cave_seed} has no patches (worlds.yaml cave.patches)")
            base = SimpleNamespace(world=self.world, sim=self.sim, terrain=self.world.name)
            self.core.policy_name, self.core.policy = policy, NavPatchOracle(base, ORACLES[policy])
        n = self.sim.n_joints
        pid_p = node_parameters("cobra_joint_ctrl", "joint_ctrl", "pid.yaml")
        self.ctrl = JointCtrl(JointPID(n, load_gains(n)), lockstep=True,
                              delay=int(pid_p.get("target_delay_ticks", 1)))
        self.stepper = SimStepper(self.sim, "lockstep", sim_p["odom_rate"])
        self.waypoint = None
        self.status = None

    def run(self, time_limit: float, record: bool = True) -> CaveRun:
        out = CaveRun(self.cave_seed, self.policy_name, tuple(self.goal))
        sim, nav = self.sim, self.nav
        nav.set_goal(self.goal[0], self.goal[1], 0.0)      # planned from the first /odom's pose
        last_xyz, falling = None, False
        limit_ticks = int(round(time_limit * 1e9 / self.tick_ns))
        tick = self.stepper.tick()
        while self.stepper.ticks <= limit_ticks:
            ns = tick.ns
            q, qd = sim.joint_positions(), sim.joint_velocities()
            if tick.tactile:
                self.core.put("tactile", ns, np.c_[sim.taxel_positions(), sim.tactile()].astype(np.float32))   # /tactile's points
            odom = None
            if tick.odom:
                pos, yaw = sim.robot_pose()
                odom = (float(pos[0]), float(pos[1]), float(pos[2]), msg_yaw(yaw))
                wp, st = nav.update(odom[0], odom[1], odom[3])
                if nav.route is not None and not out.plan:
                    out.plan = [tuple(map(float, p)) for p in nav.route.path]
                if "replan" in st.message:
                    out.replans += 1
                if wp is not None:
                    self.waypoint = (ns, float(wp[0]), float(wp[1]), msg_yaw_math(float(wp[2])))
                if st.message == "goal reached":
                    out.success, out.reason, out.time_s = True, "goal reached", ns / 1e9
                    break
                if st.level == "ERROR":
                    out.reason, out.time_s = f"failed: {st.message}", ns / 1e9
                    break
                xyz = np.array(odom[:3])
                if last_xyz is not None:
                    out.path_m += float(np.hypot(*(xyz[:2] - last_xyz[:2])))
                    vz = (xyz[2] - last_xyz[2]) / (self.stepper.odom_every * self.tick_ns / 1e9)
                    if vz < -FALL_SPEED and not falling:
                        out.falls += 1
                    falling = vz < -FALL_SPEED
                last_xyz = xyz
                if record:
                    out.trajectory.append((ns / 1e9, *odom))
            # /local_nav: its core pairs the inputs of the tick and answers it
            core = self.core
            core.put("states", ns, q.copy())
            if odom is not None:
                core.put("odom", ns, odom)
            if self.waypoint is not None and self.waypoint[0] == ns:
                core.put("waypoint", ns, self.waypoint[1:])
            if core.due(ns) and core.reads_state:
                core.put("imu", ns, sim.imu()["orientation"].copy())
            answers, wait = core.update()
            if wait is not None:
                out.reason = (f"no /odom and /waypoint at a policy tick (odom_rate must divide the policy step): "
                              f"waiting for {wait.what}")
                break
            for a in answers:
                if record and a.selection is not None:
                    out.selection.append((a.ns / 1e9, [int(v) for v in a.selection]))
            # /joint_ctrl: its core pairs the tick with the targets of target_delay_ticks before
            ctrl = self.ctrl
            ctrl.put("states", ns, (q, qd))
            for a in answers:
                ctrl.put("targets", a.ns, (a.targets, None))
            done, wait = ctrl.update()
            if wait is not None:
                out.reason = f"/joint_ctrl waits for {wait.what}"
                break
            effort = done[-1].effort
            # /cobra_sim: steps on the command stamped t (a divergence: it goes on from the reset state)
            self.stepper.put(ns, effort)
            tick = self.stepper.update()
            out.diverged += tick.diverged is not None
        else:
            out.reason, out.time_s = "time limit", time_limit
        return out


def run_job(job: tuple) -> dict:
    """One (cave_seed, method, time_limit[, planner]) run in a worker process: its summary,
    trajectory, gait selection and first plan (for the report's figures). ``planner``: planner
    parameters in place of config/planner.yaml's (evaluate.py caves --planner-param)."""
    cave_seed, method, time_limit, *planner = job
    import torch
    torch.set_num_threads(1)
    from cobra_sim.worlds import make_world
    start, goal = corners(make_world("cave", "T1", cave_seed))
    run = InProcessStack(cave_seed, method, start, goal, planner[0] if planner else None).run(time_limit)
    return {**run.summary(), "diverged": run.diverged, "replans": run.replans, "start": list(start),
            "goal": list(goal), "trajectory": run.trajectory, "selection": run.selection, "plan": run.plan}


def write_run(folder, run: dict) -> None:
    """``<method>_cave<seed>.csv`` (t, x, y, z, yaw at 2 Hz; the gait of each joint per policy
    step where the policy chooses per joint) and ``.json`` (the summary and the first plan)."""
    from pathlib import Path
    import json
    stem = Path(folder) / f"{run['method']}_cave{run['cave_seed']}"
    traj = np.asarray(run["trajectory"], float)[::10]
    np.savetxt(stem.with_suffix(".csv"), traj, fmt="%.3f", delimiter=",", header="t,x,y,z,yaw", comments="")
    meta = {k: v for k, v in run.items() if k not in ("trajectory", "selection")}
    sel = run["selection"]
    if sel and any(len(set(g)) > 1 for _, g in sel):      # per-joint choices (the Adaptors)
        meta["selection"] = [[round(t, 2), g] for t, g in sel]
    stem.with_suffix(".json").write_text(json.dumps(meta))


def cave_table(runs: list[dict], methods) -> str:
    """Per method: successes, mean time to goal and path of the successful runs, falls."""
    lines = ["| method | success | time to goal (s) | path (m) | falls |", "|---|---|---|---|---|"]
    for m in methods:
        rs = [r for r in runs if r["method"] == m]
        if not rs:
            lines.append(f"| {m} | missing | missing | missing | missing |")
            continue
        ok = [r for r in rs if r["success"]]
        mean = lambda k: f"{np.mean([r[k] for r in ok]):.0f}" if ok else "-"  # noqa: E731
        lines.append(f"| {m} | {len(ok)}/{len(rs)} | {mean('time_s')} | {mean('path_m')} | "
                     f"{sum(r['falls'] for r in rs)} |")
    return "\n".join(lines)


def ros_check(cave_seed: int, method: str, sim_time: float, out, run_stack) -> dict:
    """The same run through the real ROS stack (``run_stack``: the path of scripts/run_stack.py,
    the user's command, run in lockstep) and in process: the CoM positions at the ROS run's
    10 Hz trajectory rows, and how far apart they are."""
    import csv
    import subprocess
    import sys
    from pathlib import Path
    from cobra_sim.worlds import make_world
    start, goal = corners(make_world("cave", "T1", cave_seed))
    out = Path(out)
    cmd = [sys.executable, str(run_stack), "--cave-seed", str(cave_seed), "--policy", method, "--start", *map(str, start),
           "--goal", *map(str, goal), "--sim-time", str(sim_time), "--timeout", str(max(120.0, 3 * sim_time)),
           "--out", str(out), "--quiet"]
    ros = subprocess.run(cmd, capture_output=True, text=True)
    rows = list(csv.DictReader(open(out / "trajectory.csv"))) if (out / "trajectory.csv").exists() else []
    if not rows:
        raise RuntimeError(f"run_stack.py wrote no trajectory (exit {ros.returncode}):\n{ros.stdout[-2000:]}{ros.stderr[-2000:]}")
    local = InProcessStack(cave_seed, method, start, goal).run(sim_time)
    here = {round(t, 2): (x, y) for t, x, y, *_ in local.trajectory}
    pairs = [(float(r["time"]), (float(r["com_x"]), float(r["com_y"])), here.get(round(float(r["time"]), 2)))
             for r in rows]
    pairs = [(t, a, b) for t, a, b in pairs if b is not None]
    gaps = np.array([np.hypot(a[0] - b[0], a[1] - b[1]) for _, a, b in pairs])
    apart = [t for (t, _, _), g in zip(pairs, gaps) if g > 0.01]
    return {"cave_seed": cave_seed, "method": method, "sim_time_s": sim_time, "rows": len(pairs),
            "max_gap_m": float(gaps.max()), "mean_gap_m": float(gaps.mean()),
            "apart_from_s": apart[0] if apart else None, "ros_exit": ros.returncode,
            "ros_output": (ros.stdout + ros.stderr)[-3000:],
            "times": [t for t, _, _ in pairs], "ros_xy": [a for _, a, _ in pairs], "inproc_xy": [b for _, _, b in pairs]}
