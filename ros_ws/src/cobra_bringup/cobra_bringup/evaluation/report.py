"""results/REPORT.md from the evaluation's results (evaluate.py all): the tables, the paper's
claims with the numbers that decide them, and links to the figures."""

from __future__ import annotations

import json

import numpy as np

from cobra_bringup.evaluation import paper
from cobra_bringup.evaluation.caves import cave_table
from cobra_bringup.evaluation.generalization import table

LIBRARY = [f"M{i}" for i in range(1, 7)]


def mean(returns, m, t):
    c = returns.get(m, {}).get(t)
    return None if c is None else c["mean"]


def ratio(a, b):
    return None if a is None or b is None or b <= 0 else a / b


def mean_ratio(returns, a, b, terrains):
    """Method a's mean return over ``terrains`` over method b's; None if a cell is missing."""
    va, vb = ([mean(returns, m, t) for t in terrains] for m in (a, b))
    if not terrains or any(v is None for v in va + vb):
        return None
    return float(np.mean(va) / np.mean(vb))


def fmt(x, digits=2):
    return "missing" if x is None else f"{x:.{digits}f}"


MIN_EPISODES, MIN_Z = 40, 2.0      # DEVELOPERS' rule: "A beats B" at 2 paired standard errors, 40 episodes


def lead(returns, a, b, t):
    """The paired difference a - b on terrain t (learning.episodes.paired), or None where a
    cell or its per-episode returns are missing."""
    from cobra_local_nav.learning.episodes import paired
    ca, cb = returns.get(a, {}).get(t), returns.get(b, {}).get(t)
    if not ca or not cb or "returns" not in ca or "returns" not in cb or len(ca["returns"]) != len(cb["returns"]):
        return None
    return paired(ca["returns"], cb["returns"]) if len(ca["returns"]) > 1 else None


def clear(d) -> bool:
    """Whether a paired difference is a lead by the rule (>= 2 standard errors, >= 40 episodes)."""
    return d is not None and d["n"] >= MIN_EPISODES and d["z"] >= MIN_Z


def z_text(d) -> str:
    return "" if d is None else f", paired {d['diff']:+.1f} ± {d['sem']:.1f} (z {d['z']:.1f}, {d['n']} episodes)"


def diagonal(returns: dict, library: list[str], label: str) -> str:
    """The diagonal claim over ``library`` (one gait per curriculum terrain, in order T1..T6)."""
    diag, clearly = [], 0
    for i, m in enumerate(library, 1):
        t = f"T{i}"
        cells = {k: mean(returns, k, t) for k in library}
        if cells[m] is not None and all(v is not None for v in cells.values()):
            diag.append(max(cells, key=cells.get) == m)
            runner = max((k for k in library if k != m), key=cells.get)
            clearly += diag[-1] and clear(lead(returns, m, runner, t))
    if len(diag) < len(library):
        return f"- **Diagonal of {label}**: {len(library) - len(diag)} of T1-T6 lack a cell of {label}, not decided."
    return (f"- **Diagonal of {label}** (each gait best on its own terrain): {sum(diag)} of 6 terrains by the mean, "
            f"{clearly} of 6 by {MIN_Z:.0f} paired standard errors over the runner-up (paper: 6 of 6; the "
            f"issue asks for 5) -> {'reproduced' if clearly >= 5 else 'not reproduced'}.")


def over_dr_and_best_gait(returns: dict, ours: str, library: list[str], label: str) -> list[str]:
    """C2 on T7 and T8: ``ours`` against DR and against the best gait of the library it chooses among."""
    out = []
    for t in ("T7", "T8"):
        mine, dr = mean(returns, ours, t), mean(returns, "dr", t)
        mis = [mean(returns, m, t) for m in library]
        best_mi = max((v for v in mis if v is not None), default=None)
        r_dr, r_mi = ratio(mine, dr), ratio(mine, best_mi)
        if r_dr is None or r_mi is None:
            out.append(f"- **{t}, {label} / DR and {label} / best Mi**: missing cells, not decided.")
            continue
        best_m = max((m for m in library if mean(returns, m, t) is not None), key=lambda m: mean(returns, m, t))
        d_dr, d_mi = lead(returns, ours, "dr", t), lead(returns, ours, best_m, t)
        paired_known = d_dr is not None and d_mi is not None
        ok = clear(d_dr) and clear(d_mi) if paired_known else r_dr > 1 and r_mi > 1
        out.append(f"- **{t}, {label} / DR** {fmt(r_dr)}{z_text(d_dr)} (paper {paper.OURS_OVER_DR[t]}) and **{label} / best Mi** "
                   f"({best_m}) {fmt(r_mi)}{z_text(d_mi)} (paper {paper.OURS_OVER_BEST_MI[t]}) -> "
                   f"{'reproduced (ahead of both)' if ok else 'not reproduced'}.")
    return out


def chooses_among(policy: str) -> list[str]:
    """The gait library a shipped Adaptor policy chooses among, in order: the names of its
    manifest's ``library_sha256`` (what library.check_library holds it to); M1-M6 where the
    manifest cannot be read or names none."""
    from cobra_local_nav.library import policies_dir
    try:
        names = list(json.loads((policies_dir() / policy / "manifest.json").read_text())["library_sha256"])
    except (OSError, ValueError, KeyError, TypeError):
        names = []
    return names or list(LIBRARY)


def library_label(names: list[str]) -> str:
    from cobra_local_nav.library import NEXT_LIBRARY
    return {tuple(LIBRARY): "M1-M6", tuple(NEXT_LIBRARY): "the new library"}.get(tuple(names), ", ".join(names))


def claims(returns: dict, mixing: dict | None) -> list[str]:
    """The paper's claims about Table 1, each with our numbers and whether they reproduce it:
    the diagonal of the first library (M1-M6) and of the new one
    (cobra_local_nav.library.NEXT_LIBRARY); C2 for each shipped Adaptor, decSAC (``adaptive``)
    and the centralized ``sac``, over the library it chooses among (chooses_among)."""
    from cobra_local_nav.library import NEXT_LIBRARY
    dec, central = chooses_among("adaptive"), chooses_among("sac")
    out = [diagonal(returns, LIBRARY, "M1-M6"), diagonal(returns, list(NEXT_LIBRARY), "the new library")]
    out += over_dr_and_best_gait(returns, "adaptive", dec, "Ours")
    out += over_dr_and_best_gait(returns, "sac", central, "SAC")
    terrains = sorted({t for m in returns.values() for t in m})
    r = mean_ratio(returns, "adaptive", "sac", terrains)
    apart = "" if dec == central else (f" (over different libraries: decSAC chooses among {library_label(dec)}, "
                                       f"SAC among {library_label(central)})")
    out.append("- **decSAC within 10 % of SAC**: missing cells, not decided." if r is None else
               f"- **decSAC within 10 % of SAC**: decSAC / SAC over {', '.join(terrains)} = {r:.2f}{apart} -> "
               f"{'reproduced' if r >= 0.9 else 'not reproduced'}.")
    r = mean_ratio(returns, "tac", "cpg", terrains)
    out.append("- **Tac ineffective**: missing cells, not decided." if r is None else
               f"- **Tac (raw touch in the state) is ineffective**: Tac / CPG = {r:.2f} -> "
               f"{'reproduced (no better than CPG)' if r <= 1.0 else 'not reproduced (Tac beats CPG)'}.")
    if mixing:
        one, soft = mixing.get("adaptive"), mixing.get("adaptive_softmax")
        if one and soft:
            e1 = np.mean([c["entropy_over_log_m"] for c in one.values()])
            e2 = np.mean([c["entropy_over_log_m"] for c in soft.values()])
            r1 = np.mean([c["return"] for c in one.values()])
            r2 = np.mean([c["return"] for c in soft.values()])
            mixture = chooses_among("adaptive_softmax")
            apart = "" if mixture == dec else (f" (over different libraries: the mixture over {library_label(mixture)}, "
                                               f"decSAC over {library_label(dec)})")
            out.append(f"- **One-hot against the softmax mixture**: weight entropy {e1:.2f} against {e2:.2f} log m "
                       f"(1 = the average gait), return {r1:.1f} against {r2:.1f}{apart} -> "
                       f"{'reproduced (the mixture drifts toward the average and scores less)' if e2 > 0.5 and r2 < r1 else 'not reproduced'}.")
    return out


def speed_table(speed: dict) -> str:
    cols = [str(n) for n in paper.TABLE3_SENSORS] + ["207"]
    lines = ["| simulator | " + " | ".join(f"{c} sensors" for c in cols) + " |", "|---" * (len(cols) + 1) + "|"]
    for world, row in speed.get("rtf", {}).items():
        lines.append(f"| ours, MuJoCo + tactile skin, {world} (this machine) | "
                     + " | ".join(f"{row[c]:.1f}" if c in row else "" for c in cols) + " |")
    for sim, vals in paper.TABLE3_RTF.items():
        lines.append(f"| paper: {sim} (its Table 3) | " + " | ".join("NaN" if v is None else f"{v}" for v in vals) + " | |")
    return "\n".join(lines)


def write(folder, header: dict, res: dict) -> str:
    """REPORT.md in ``folder`` (figures under figures/); returns its text."""
    g = res.get("generalization", {})
    lines = ["# Evaluation report", "",
             f"Generated by `{header['command']}` at commit {header['commit']} on {header['date']}"
             f" ({header['machine']}; {header['wall_min']:.0f} min).", ""]
    if res.get("unavailable"):
        lines += ["Not evaluated (shown as missing): " + "; ".join(f"`{m}`: {why}" for m, why in res["unavailable"].items()), ""]
    lines += ["## 1. Generalization (paper Table 1)", "",
              f"Mean ± standard error of the episode return, {g.get('episodes', '?')} episodes per cell (reset seeds "
              f"{g.get('seeds', ['?', '?'])[0]}-{g.get('seeds', ['?', '?'])[-1]} on the held-out heightfields "
              f"{g.get('terrain_seeds', ['?', '?'])[0]}-{g.get('terrain_seeds', ['?', '?'])[-1]}, the same episodes "
              "for every method), 30 s episodes with a random goal 2-4 m away.", "", table(g.get("returns", {}), g.get("methods", []), g.get("terrains", [])), "",
              "![heatmap](figures/generalization.png)", "", "Claims of the paper:", ""]
    lines += claims(g.get("returns", {}), res.get("mixing"))
    lines += ["", "## 2. Training curves (paper Fig. 9)", "", "From each shipped policy's progress.csv "
              "(one seed each: mean return of the last 20 training episodes).", "",
              "![curves](figures/learning_curves.png)", ""]
    c = res.get("caves", {})
    lines += ["## 3. Cave navigation (paper Fig. 10 and 13)", "",
              f"Caves {c.get('cave_seeds')}, from the free block nearest one corner to the one nearest the "
              f"opposite corner, A* plan, waypoints and local policy as the stack runs them (in process, "
              f"lockstep); a run that does not arrive within {c.get('time_limit_s', '?')} s of sim time failed. "
              "Time and path: means over the successful runs. A fall: the CoM descending faster than 1 m/s.", "",
              cave_table(c.get("runs", []), c.get("methods", [])), "", "![caves](figures/caves.png)", ""]
    rc = res.get("ros_check")
    if rc:
        lines += [f"The same run through the ROS stack (`run_stack.py`, lockstep): {rc['method']} in cave "
                  f"{rc['cave_seed']} for {rc['sim_time_s']:.0f} s of sim time, {rc['rows']} trajectory rows at 10 Hz; "
                  f"largest distance between the two CoM trajectories {rc['max_gap_m']:.2g} m "
                  + ("(identical to the file's 12 digits)." if rc["max_gap_m"] < 1e-6 else
                     f"(they part after {rc['apart_from_s']} s of sim time)."), ""]
    lines += ["## 4. CoM trajectory (paper Fig. 12)", "", res.get("com_caption", ""), "",
              "![com](figures/com_trajectory.png)", ""]
    lines += ["## 5. Tactile patterns (paper Fig. 2)", "",
              "Taxel forces over time, each scripted gait on flat ground (T1) and on the 12° slope (T3), "
              f"{res.get('tactile_seconds', 6):.0f} s after 2 s of settling; and the gait per joint of "
              f"{res.get('selection_of', 'Ours')} over its cave run.", "",
              "![tactile](figures/tactile_patterns.png)", "", "![selection](figures/gait_selection.png)", ""]
    lines += ["## 6. Simulator speed (paper Table 3)", "",
              "Real-time factor of physics + PID + skin while sidewinding, from `scripts/bench.py sim` "
              "(cobra_bringup.benchmarks.sim) on this machine; the paper's rows are quoted from its Table 3 "
              "(its hardware and model).", "", speed_table(res.get("speed", {})), ""]
    text = "\n".join(lines) + "\n"
    (folder / "REPORT.md").write_text(text)
    return text
