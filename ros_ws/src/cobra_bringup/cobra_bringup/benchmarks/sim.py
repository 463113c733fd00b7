"""Simulator speed with and without the tactile skin, env overhead, and scripted gait speeds."""

from __future__ import annotations

import statistics
import sys
import time

TAXEL_COUNTS = (0, 50, 100, 150, 200, 207)
PAPER_MUJOCO_RTF = {0: 110.3, 50: 31.79, 100: 24.37, 150: 19.92, 200: 12.37}  # paper Table 3


def gait_targets(n_ticks: int, dt: float, gait: str = "sidewinding"):
    import numpy as np
    from cobra_local_nav.cpg import CPG
    from cobra_local_nav.gaits import cpg_config, get_gait
    cfg = cpg_config()
    cpg = CPG(11, a=cfg["a"], mu=cfg["mu"], dt=dt)
    cpg.set_inputs(*get_gait(gait).cpg_inputs())
    cpg.reset()
    return np.array([cpg.step() for _ in range(n_ticks)])


class SimCase:
    """One timed configuration: a CobraSim with n taxels (or <touch> sensors) on a world."""

    def __init__(self, world, n_taxels: int, touch: bool, targets):
        from cobra_joint_ctrl.pid import JointPID, load_gains
        from cobra_sim.core import CobraSim
        from cobra_sim.params import load_robot_params
        params = load_robot_params()
        params = params.with_overrides(tactile={"n_taxels": 207 if touch else n_taxels})
        self.sim = CobraSim(world, params, touch_reference=touch)
        self.pid = JointPID(self.sim.n_joints, load_gains(self.sim.n_joints))
        self.read_tactile = n_taxels > 0 and not touch
        rates = params.simulation
        self.every = int(round(rates["control_rate"] / rates["tactile_rate"]))
        self.targets = targets

    def run(self) -> float:
        """Wall seconds for the whole target sequence, from the same start every time."""
        sim, pid = self.sim, self.pid
        sim.reset()
        pid.reset(sim.joint_positions())
        dt, every, read = sim.control_dt, self.every, self.read_tactile
        start = time.perf_counter()
        for k, target in enumerate(self.targets):
            sim.step(pid.update(target, sim.joint_positions(), sim.joint_velocities(), dt))
            if read and k % every == 0:
                sim.tactile()
        return time.perf_counter() - start


def env_overhead(terrain: str, targets) -> dict:
    """Env wall time per simulated second / bare mj_step time on the very same states."""
    import mujoco
    import numpy as np
    from cobra_sim.env import CobraTerrainEnv
    env = CobraTerrainEnv(terrain=terrain, episode_time=1e4)
    env.reset(seed=0)
    model, data = env.sim.model, env.sim.data
    spec = mujoco.mjtState.mjSTATE_INTEGRATION
    size = mujoco.mj_stateSize(model, spec)
    states = np.zeros((len(targets), size))
    env_wall = 0.0
    for k, target in enumerate(targets):      # each call timed alone, as the bare steps below are
        mujoco.mj_getState(model, data, states[k], spec)
        t0 = time.perf_counter()
        env.step(target)
        env_wall += time.perf_counter() - t0
    bare = 0.0
    for k in range(len(targets)):
        mujoco.mj_setState(model, data, states[k], spec)
        t0 = time.perf_counter()
        mujoco.mj_step(model, data, nstep=env.sim.substeps)
        bare += time.perf_counter() - t0
    return {"env_wall": env_wall, "bare_wall": bare}


def paired_ratio(base_walls: list, other_walls: list) -> float:
    """RTF(other) / RTF(base), the median over repeats of runs made back to back."""
    return statistics.median(b / o for b, o in zip(base_walls, other_walls))


def bench_sim(args) -> dict:
    from cobra_sim.worlds import make_cave, make_terrain
    worlds = {"terrain": make_terrain(args.terrain, 0), "cave": make_cave(0)}
    dt = 0.01
    n_ticks = int(round(args.seconds / dt))
    targets = gait_targets(n_ticks, dt)
    cases = {}
    for name, world in worlds.items():
        counts = TAXEL_COUNTS if name == "terrain" else (0, 207)
        for n in counts:
            cases[(name, str(n))] = SimCase(world, n, False, targets)
        cases[(name, "touch")] = SimCase(world, 0, True, targets)
    from cobra_local_nav.gaits import gait_names
    gait_runs = {g: gait_targets(n_ticks, dt, g) for g in gait_names()}
    walls = {key: [] for key in cases}
    overhead = {g: [] for g in gait_runs}
    for case in cases.values():          # warm-up: loads the compiled kernels, fills caches
        case.run()
    for rep in range(args.repeats):
        for key, case in cases.items():
            walls[key].append(case.run())
        for gait, gait_run in gait_runs.items():
            overhead[gait].append(env_overhead(args.terrain, gait_run))
        if not args.json:
            print(f"  repeat {rep + 1}/{args.repeats} done", file=sys.stderr, flush=True)
    rtf = {k: args.seconds / statistics.median(v) for k, v in walls.items()}
    # Env overhead over the gait library: total env wall time over total bare mj_step time,
    # each gait driving the env for the same simulated time (per gait too, in the JSON).
    per_gait = {g: statistics.median(o["env_wall"] / o["bare_wall"] for o in runs)
                for g, runs in overhead.items()}
    env_ratio = statistics.median(
        sum(overhead[g][r]["env_wall"] for g in overhead) / sum(overhead[g][r]["bare_wall"] for g in overhead)
        for r in range(args.repeats))
    out = {
        "rtf": {w: {n: round(rtf[(w, n)], 2) for (ww, n) in cases if ww == w and n != "touch"}
                for w in worlds},
        "touch_reference_rtf": {w: round(rtf[(w, "touch")], 2) for w in worlds},
        "env_overhead": round(env_ratio, 3),
        "env_overhead_per_gait": {g: round(v, 3) for g, v in per_gait.items()},
        "ratio_207_to_0": {w: round(paired_ratio(walls[(w, "0")], walls[(w, "207")]), 3) for w in worlds},
        "touch_ratio_to_0": {w: round(paired_ratio(walls[(w, "0")], walls[(w, "touch")]), 3) for w in worlds},
        "paper_mujoco_rtf": PAPER_MUJOCO_RTF,
        "setup": {"terrain": args.terrain, "cave_seed": 0, "simulated_s": args.seconds,
                  "repeats": args.repeats, "gait": "sidewinding", "tactile_rate_hz": 50,
                  "env_gaits": list(gait_runs)},
    }
    return out


def bench_gaits(args) -> dict:
    """Speed of every scripted gait on flat ground and on each terrain (seeded, open loop)."""
    import numpy as np
    from cobra_local_nav.gaits import gait_names
    from cobra_local_nav.open_loop import GaitRunner, speed
    from cobra_sim.core import CobraSim
    from cobra_sim.worlds import World, make_terrain, terrain_names
    flat = World(name="flat", description="flat plane", heights=np.zeros((161, 161)), cell=0.1,
                 origin=(-8.0, -8.0), friction=1.0, seed=0)
    worlds = {"flat": flat, **{t: make_terrain(t, args.seed) for t in terrain_names()}}
    table = {}
    for name, world in worlds.items():
        table[name] = {}
        for gait in gait_names():
            log = GaitRunner(CobraSim(world), gait).run(args.seconds, tactile=False)
            table[name][gait] = round(speed(log), 3)
        if not args.json:
            print(f"  {name} done", file=sys.stderr, flush=True)
    best = {w: max(row, key=row.get) for w, row in table.items()}
    return {"speed_m_s": table, "best": best, "body_length_m": 1.7,
            "setup": {"seconds": args.seconds, "terrain_seed": args.seed, "speed_after_s": 2.0}}


def print_gaits(out: dict) -> None:
    gaits = list(next(iter(out["speed_m_s"].values())))
    print("Scripted gait speed, m/s (body lengths/s), open loop from rest, after the first 2 s")
    print(f"{'world':<7}" + "".join(f"{g:>24}" for g in gaits) + "   best")
    for world, row in out["speed_m_s"].items():
        cells = "".join(f"{row[g]:>14.3f} ({row[g] / 1.7:.3f})" for g in gaits)
        print(f"{world:<7}{cells}   {out['best'][world]}")


def print_sim(out: dict) -> None:
    print("Real-time factor (simulated s / wall s, one core): physics + PID + tactile")
    header = "world     " + "".join(f"{n:>9}" for n in TAXEL_COUNTS) + "   <touch>x207"
    print(header)
    for w, row in out["rtf"].items():
        cells = "".join(f"{row.get(str(n), float('nan')):9.2f}" if str(n) in row else f"{'-':>9}"
                        for n in TAXEL_COUNTS)
        print(f"{w:<10}{cells}{out['touch_reference_rtf'][w]:14.2f}")
    paper = "".join(f"{PAPER_MUJOCO_RTF[n]:9.2f}" if n in PAPER_MUJOCO_RTF else f"{'-':>9}" for n in TAXEL_COUNTS)
    print(f"{'paper':<10}{paper}   (paper Table 3, MuJoCo)")
    for w in out["rtf"]:
        print(f"{w}: RTF(207 taxels) / RTF(0) = {out['ratio_207_to_0'][w]:.3f} (target >= 0.95); "
              f"<touch> reference / RTF(0) = {out['touch_ratio_to_0'][w]:.3f}")
    per_gait = ", ".join(f"{g} {v:.3f}" for g, v in out["env_overhead_per_gait"].items())
    print(f"env wall time per simulated s / bare mj_step time = {out['env_overhead']:.3f} over the "
          f"four scripted gaits (target <= 1.25); per gait: {per_gait}")
