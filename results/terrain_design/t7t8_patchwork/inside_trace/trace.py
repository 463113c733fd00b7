"""One episode of residual_T6 on T7 (field 100000, reset seed 30000), traced step by step, run
as its own policy or inside the Adaptors' library (session 39, a diagnostic: it monkeypatches the
library path to round as the gait's own env does). Each run writes OUT/<name>.pkl (OUT: the
environment variable, default /tmp/inside_gap):

    .venv/bin/python trace.py own                 # the gait's own env, as evaluate.py generalization
    .venv/bin/python trace.py inside              # inside the library, as evaluate.py patches
    .venv/bin/python trace.py inside f32          # the action scaled and the CPG inputs cast as the own env does
    .venv/bin/python trace.py inside f32 order    # and the CPG bank's phases in CPG.step's order

then `.venv/bin/python cmp.py OUT/insidef32order.pkl` prints, step by step, the largest difference
from the own run in the observation, pose, action and CPG inputs (cmp_all_aligned.txt: the last
variant, equal to the own run at every step).
"""
import os
import sys, time, pickle
import numpy as np, torch
torch.set_num_threads(1)
from cobra_bringup.evaluation.generalization import load_worker, deterministic
from cobra_local_nav.learning.episodes import run_episodes
from cobra_local_nav.learning.rollout import make_env
from cobra_local_nav.library import NEXT_LIBRARY
from cobra_local_nav.learning.oracle import OneGait

OUT = os.environ.get("OUT", "/tmp/inside_gap")
SEEDS = [(100000, 30000)]
G = "residual_T6"


def setup(which: str, f32: bool = False, order: bool = False, first_field: int = SEEDS[0][0], log=None):
    """(env, policy) of residual_T6 on T7: ``which`` "own" (its own env, as evaluate.py
    generalization) or "inside" (the Adaptors' env, as evaluate.py patches), ``f32`` and ``order``
    the two alignments above; ``log`` (a dict of lists) records each step when given."""
    rec = log is not None
    if which == "own":
        worker, _ = load_worker(G, "T7")
        env = worker.env
        w = env
        while not hasattr(w, "residual"):
            w = w.env
        pol = deterministic(worker)
        if rec:
            orig_set = w.cpg.set_inputs
            def rec_set(R, om, th, de):
                log["inp"].append(np.concatenate([R, om, th, de]).astype(float))
                return orig_set(R, om, th, de)
            w.cpg.set_inputs = rec_set
        def policy(env_, obs):
            a = pol(env_, obs)
            if rec:
                log["obs"].append(np.asarray(obs, float).copy())
                log["act"].append(np.asarray(a, float).copy())
                x, y, _, yaw = env_.unwrapped.sim.robot_frame()
                log["pose"].append((x, y, yaw, *env_.unwrapped.goal_pos[:2]))
            return a
        return env, policy
    env = make_env({"id": "CobraAdaptive-v0", "kwargs": {"library": list(NEXT_LIBRARY), "terrain": "T7",
                    "terrain_seed": first_field, "episode_time": 30.0}})
    w = env
    while not hasattr(w, "bank"):
        w = w.env
    i = list(NEXT_LIBRARY).index(G)
    actor = w.gaits.gaits[i]
    orig_ea = actor.env_action
    from cobra_local_nav.networks import scale_action
    def own_scaling(states):    # as RolloutWorker.env_action: the float32 tanh output scaled by float64 bounds
        with torch.no_grad():
            a, _ = actor.actor(torch.as_tensor(np.asarray(states, np.float32)), deterministic=True)
        return scale_action(a.numpy(), actor.low, actor.high)
    def rec_ea(states):
        a = own_scaling(states) if f32 else orig_ea(states)
        if rec:
            log["obs"].append(np.asarray(states[0], float).copy())
            log["act"].append(np.asarray(a[0], float).copy())
        return a
    actor.env_action = rec_ea
    orig_set = w.bank.set_inputs
    from cobra_local_nav.cpg import action_bounds
    lo, hi = action_bounds(11)
    def rec_set(R, om, th, de):
        if f32:   # as CobraCPG-v0 step(): the inputs cast to float32, then clipped in float64
            v = np.clip(np.concatenate([R[i], om[i], th[i], de[i]]).astype(np.float32), lo, hi)
            R, om, th, de = (np.array(p, float) for p in (R, om, th, de))
            R[i], om[i], th[i], de[i] = v[:11], v[11:22], v[22:32], v[32:]
        if rec:
            log["inp"].append(np.concatenate([R[i], om[i], th[i], de[i]]).astype(float))
        return orig_set(R, om, th, de)
    w.bank.set_inputs = rec_set
    one = OneGait(i)
    if order:       # the bank's phases in CPG.step's own operation order (A @ phi per gait)
        import types
        def cpg_order_step(self, dt=None, weights=None):
            dt = self.dt if dt is None else dt
            self.r_dot += dt * self.a * (self.a / 4.0 * (self.R - self.r) - self.r_dot)
            self.r += dt * self.r_dot
            for k in range(self.m):
                self.phi[k] += dt * (self.omega[k] + self.A @ self.phi[k] + self.B @ self.theta[k])
            return self.r * np.sin(self.phi) + self.delta
        w.bank.step = types.MethodType(cpg_order_step, w.bank)
    def policy(env_, obs):
        if rec:
            x, y, _, yaw = env_.unwrapped.sim.robot_frame()
            log["pose"].append((x, y, yaw, *env_.unwrapped.goal_pos[:2]))
        return one(env_, obs)
    return env, policy


if __name__ == "__main__":
    os.makedirs(OUT, exist_ok=True)
    which = sys.argv[1]
    log = {"obs": [], "act": [], "inp": [], "pose": [], "rew": []}
    t0 = time.time()
    env, policy = setup(which, len(sys.argv) > 2, len(sys.argv) > 3, log=log)
    eps = run_episodes(env, policy, SEEDS)
    log["eps"] = eps
    print(which, eps, f"{time.time()-t0:.1f}s", file=sys.stderr)
    pickle.dump(log, open(os.path.join(OUT, "".join(sys.argv[1:]) + ".pkl"), "wb"))     # own.pkl, insidef32order.pkl, ...
