"""Phase 2's premise on the patchwork terrains (issue 18): each gait of a library alone, against
the per-patch oracle (cobra_local_nav.learning.oracle), all in CobraAdaptive-v0 over that
library, on the same (terrain seed, reset seed) episodes. One cell (method x terrain) per job,
run in a worker process. The premise holds on a terrain where no single gait comes within
10 % of the oracle. Beside them, the tilt switches: what proprioception alone gets (no map), and
what touch alone gets (the slope the skin feels, under the whole body or under each joint)."""

from __future__ import annotations

ORACLES = ("oracle", "oracle_joint")          # the whole body on the patch under its centre; per joint
SWITCHES = ("tilt_switch", "skin_switch", "skin_joint_switch")
# no map: oracle.TILT_SWITCH, SKIN_SWITCH and SKIN_JOINT_SWITCH (where their gaits are in the library)
EPISODE = {"episode_time": 30.0}


def switches_for(library) -> list[str]:
    """The SWITCHES whose two gaits ``library`` holds."""
    return [name for name in SWITCHES if {switch_spec(name)[k] for k in ("tilted", "level")} <= set(library)]


def switch_spec(name: str) -> dict:
    """oracle.tilt_switch's kwargs of the switch ``name`` (one of SWITCHES)."""
    from cobra_local_nav.learning import oracle
    return {"tilt_switch": oracle.TILT_SWITCH, "skin_switch": oracle.SKIN_SWITCH,
            "skin_joint_switch": oracle.SKIN_JOINT_SWITCH}[name]


def patch_cell(job: tuple) -> tuple:
    """(method, terrain, returns): ``method`` is a library gait's name (every joint on it), one
    of ORACLES or of SWITCHES; ``library`` the gait names, in order; optional further items:
    more CobraAdaptive-v0 kwargs (e.g. ``{"phase": "shared"}``), then the switch's kwargs
    changed from its spec (e.g. ``{"hysteresis_deg": 4.0}``), where ``"flip"`` holds
    oracle.FlipErrors' kwargs (errors injected into the switch's choices) and ``"vote": true``
    puts every joint on the joints' majority (oracle.MajorityVote)."""
    method, terrain, seeds, library, *more = job
    import torch
    torch.set_num_threads(1)
    from cobra_local_nav.learning.episodes import run_episodes
    from cobra_local_nav.learning.oracle import FlipErrors, MajorityVote, OneGait, PatchOracle, tilt_switch
    from cobra_local_nav.learning.rollout import make_env
    env = make_env({"id": "CobraAdaptive-v0", "kwargs": {"library": list(library), "terrain": terrain,
                                                         "terrain_seed": seeds[0][0], **EPISODE,
                                                         **(more[0] if more else {})}})
    gaits = env.get_wrapper_attr("library")
    if method in SWITCHES:
        changed = dict(more[1]) if len(more) > 1 else {}
        flip = changed.pop("flip", None)          # e.g. {"rate": 0.08, "per": "joint"}: oracle.FlipErrors
        vote = changed.pop("vote", False)
        policy = tilt_switch(library, **{**switch_spec(method), **changed})
        if vote:
            policy = MajorityVote(policy)
        if flip:
            policy = FlipErrors(policy, policy.tilted, policy.level, **flip)
    elif method in ORACLES:
        policy = PatchOracle(gaits, "whole" if method == "oracle" else "joint")
    else:
        policy = OneGait(list(library).index(method))
    episodes = run_episodes(env, policy, seeds)
    env.close()
    return method, terrain, [e["return"] for e in episodes]


def premise_table(results: dict, library, terrains, margin: float = 0.9) -> str:
    """Per terrain: the better oracle, the best single gait, their ratio and the oracle's paired
    lead (± its standard error); the premise holds where the best single gait scores at most
    ``margin`` of the oracle."""
    from cobra_local_nav.learning.episodes import paired
    lines = ["| terrain | oracle | best single gait | single / oracle | oracle lead | z | holds |",
             "|---|---|---|---|---|---|---|"]
    for t in terrains:
        have = [m for m in ORACLES if t in results.get(m, {})]
        singles = sorted(((results[g][t]["mean"], g) for g in library if t in results.get(g, {})), reverse=True)
        if not have or not singles:
            lines.append(f"| {t} | missing | | | | | |")
            continue
        o = max(have, key=lambda m: results[m][t]["mean"])
        om, (sm, s) = results[o][t]["mean"], singles[0]
        d = paired(results[o][t]["returns"], results[s][t]["returns"])
        ratio = sm / om if om > 0 else float("nan")
        lines.append(f"| {t} | {o} ({om:.1f}) | {s} ({sm:.1f}) | {ratio:.2f} | {d['diff']:+.1f} ± {d['sem']:.1f} | "
                     f"{d['z']:.1f} | {'yes' if ratio <= margin else 'no'} |")
    return "\n".join(lines)
