"""Distributed training throughput: env steps/s in process and with 1 and 2 Ray rollout
workers (scaling efficiency), learner updates/s beside Stable-Baselines3's SAC on the same
network sizes, and the weight-sync latency. All on the phase-1 env (CobraCPG-v0, 21-D state,
43-D action, T1), side by side in one run. With --address, the same steps/s and weight sync
against an existing Ray cluster (--cluster-workers, --worker-resource), beside the local ones."""

from __future__ import annotations

import statistics
import time

SPEC = {"id": "CobraCPG-v0", "kwargs": {"tactile": False, "terrain": "T1", "episode_time": 30.0}}
HIDDEN = (256, 256)


def steps_per_s(workers, seconds: float, chunk: int = 25) -> float:
    workers.next_chunk(chunk, None)                   # warm: envs built, first chunks in flight
    n, t0 = 0, time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        n += len(workers.next_chunk(chunk, None)["batch"]["rew"])
    return n / (time.perf_counter() - t0)


def sync_ms(pool, weights, repeats: int) -> list[float]:
    """Wall ms of one weight push to every worker of ``pool`` (put + set_weights on each)."""
    out = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        ref = pool.ray.put(weights)
        pool.ray.get([a.set_weights.remote(ref, 1) for a in pool.actors])
        out.append(1e3 * (time.perf_counter() - t0))
    return out


GEMM_OPS = ("aten::addmm", "aten::mm", "aten::bmm", "aten::baddbmm")


def gemm_ms(step, updates: int) -> float:
    """CPU ms per update spent in matrix products, over ``updates`` calls of ``step`` under
    torch.profiler (which slows the rest, not the products' own kernels)."""
    from torch.profiler import profile
    with profile() as prof:
        for _ in range(updates):
            step()
    return sum(e.self_cpu_time_total for e in prof.key_averages() if e.key in GEMM_OPS) / 1e3 / updates


def learner_updates_per_s(updates: int) -> tuple[float, float]:
    import numpy as np
    from cobra_local_nav.learning.replay import ReplayBuffer
    from cobra_local_nav.learning.sac import SAC, SACConfig
    sac, buf = SAC(21, 43, SACConfig(hidden=HIDDEN)), ReplayBuffer(21, 43, 10_000)
    rng = np.random.default_rng(0)
    buf.add_batch({"obs": rng.normal(size=(10_000, 21)), "act": rng.uniform(-1, 1, (10_000, 43)),
                   "rew": rng.normal(size=10_000), "next_obs": rng.normal(size=(10_000, 21)),
                   "done": np.zeros(10_000)})
    sac.update(buf.sample(256))
    t0 = time.perf_counter()
    for _ in range(updates):
        sac.update(buf.sample(256))
    rate = updates / (time.perf_counter() - t0)
    return rate, gemm_ms(lambda: sac.update(buf.sample(256)), max(updates // 5, 10))


def sb3_updates_per_s(updates: int) -> tuple[float, float]:
    import gymnasium as gym
    import numpy as np
    from stable_baselines3 import SAC
    import cobra_local_nav.learning  # noqa: F401  (registers CobraCPG-v0, CobraAdaptive-v0)
    env = gym.make(SPEC["id"], **SPEC["kwargs"])
    model = SAC("MlpPolicy", env, batch_size=256, buffer_size=10_000, ent_coef="auto_0.2",
                policy_kwargs={"net_arch": list(HIDDEN)}, device="cpu", verbose=0)
    rng = np.random.default_rng(0)
    for _ in range(2_000):
        model.replay_buffer.add(rng.normal(size=(1, 21)), rng.normal(size=(1, 21)), rng.uniform(-1, 1, (1, 43)),
                                rng.normal(size=1), np.zeros(1), [{}])
    model._setup_learn(total_timesteps=1)
    model.train(gradient_steps=1, batch_size=256)
    t0 = time.perf_counter()
    model.train(gradient_steps=updates, batch_size=256)
    rate = updates / (time.perf_counter() - t0)
    return rate, gemm_ms(lambda: model.train(gradient_steps=1, batch_size=256), max(updates // 5, 10))


def bench_train(args) -> dict:
    import torch
    from cobra_local_nav.networks import SquashedGaussianActor
    from cobra_local_nav.learning.cluster import Workers
    torch.set_num_threads(1)
    weights = SquashedGaussianActor(21, 43, HIDDEN).state_dict()
    out = {"env_steps_per_s": {}}
    inproc = Workers(SPEC, {"kind": "gaussian", "hidden": list(HIDDEN)}, 0, 0)
    inproc.push(weights, 0)
    out["env_steps_per_s"]["inproc"] = round(steps_per_s(inproc, args.seconds), 2)
    sync = []
    for n in (1, 2):
        pool = Workers(SPEC, {"kind": "gaussian", "hidden": list(HIDDEN)}, 0, n)
        pool.push(weights, 0)
        out["env_steps_per_s"][f"ray_{n}"] = round(steps_per_s(pool, args.seconds), 2)
        if n == 2:
            sync = sync_ms(pool, weights, args.repeats)
        pool.close()
    import ray
    ray.shutdown()
    if args.address:                 # the same measurements against an existing cluster
        pool = Workers(SPEC, {"kind": "gaussian", "hidden": list(HIDDEN)}, 0, args.cluster_workers, args.address,
                       resource=args.worker_resource)
        pool.push(weights, 0)
        out["cluster"] = {"address": args.address, "workers": args.cluster_workers,
                          "env_steps_per_s": round(steps_per_s(pool, args.seconds), 2),
                          "weight_sync_ms": round(statistics.median(sync_ms(pool, weights, args.repeats)), 2),
                          "nodes": len({w["node_id"] for w in pool.placement()})}
        pool.close()
        ray.shutdown()
    eps = out["env_steps_per_s"]
    out["scaling_efficiency_2"] = round(eps["ray_2"] / (2 * eps["ray_1"]), 3)
    out["ray_1_over_inproc"] = round(eps["ray_1"] / eps["inproc"], 3)
    (ours, ours_gemm), (sb3, sb3_gemm) = learner_updates_per_s(args.updates), sb3_updates_per_s(args.updates)
    out["learner_updates_per_s"], out["sb3_updates_per_s"] = round(ours, 1), round(sb3, 1)
    out["learner_over_sb3"] = round(ours / sb3, 3)
    # The matrix products alone: what an update costs with every other op gone, and so the most
    # that our learner could gain over SB3's without computing less (issue 17 asks for 2x).
    out["gemm_ms_per_update"] = {"learner": round(ours_gemm, 2), "sb3": round(sb3_gemm, 2)}
    out["gemm_share"] = {"learner": round(ours_gemm * ours / 1e3, 3), "sb3": round(sb3_gemm * sb3 / 1e3, 3)}
    out["learner_over_sb3_ceiling"] = round(1e3 / sb3 / ours_gemm, 2)
    out["weight_sync_ms"] = round(statistics.median(sync), 2)
    out["setup"] = {"env": SPEC, "hidden": list(HIDDEN), "batch": 256, "torch_threads": 1,
                    "seconds": args.seconds, "updates": args.updates}
    return out


def print_train(out: dict) -> None:
    e = out["env_steps_per_s"]
    print(f"env steps/s (CobraCPG-v0, 0.5 s of sim each): in process {e['inproc']:.1f}, 1 Ray worker "
          f"{e['ray_1']:.1f} ({out['ray_1_over_inproc']:.2f}x), 2 Ray workers {e['ray_2']:.1f}; "
          f"scaling efficiency {out['scaling_efficiency_2']:.2f}")
    print(f"learner updates/s (256x256, batch 256, 1 thread): ours {out['learner_updates_per_s']:.0f}, "
          f"Stable-Baselines3 SAC {out['sb3_updates_per_s']:.0f} "
          f"(ratio {out['learner_updates_per_s'] / out['sb3_updates_per_s']:.2f})")
    g, share = out["gemm_ms_per_update"], out["gemm_share"]
    print(f"matrix products per update: ours {g['learner']:.2f} ms ({share['learner']:.0%} of its update), "
          f"SB3 {g['sb3']:.2f} ms ({share['sb3']:.0%}); with nothing else left, ours could reach "
          f"{out['learner_over_sb3_ceiling']:.2f}x SB3's updates/s")
    print(f"weight sync to 2 workers (put + set_weights, median): {out['weight_sync_ms']:.1f} ms")
    if "cluster" in out:
        c = out["cluster"]
        print(f"cluster {c['address']}: {c['workers']} Ray workers on {c['nodes']} node(s) {c['env_steps_per_s']:.1f} "
              f"env steps/s ({c['env_steps_per_s'] / e['ray_2']:.2f}x the 2 local workers), weight sync "
              f"{c['weight_sync_ms']:.1f} ms ({c['weight_sync_ms'] / out['weight_sync_ms']:.2f}x local)")
