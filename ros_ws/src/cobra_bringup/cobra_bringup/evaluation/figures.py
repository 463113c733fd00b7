"""The report's figures (matplotlib, Agg), each from the results it shows."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def heatmap(returns: dict, methods, terrains, path: Path) -> None:
    """Table 1 as an image: the mean return of each method (row) on each terrain (column);
    a missing cell is grey and says so."""
    plt = _plt()
    m = np.array([[returns.get(a, {}).get(t, {}).get("mean", np.nan) for t in terrains] for a in methods])
    fig, ax = plt.subplots(figsize=(1.0 + 0.9 * len(terrains), 0.8 + 0.4 * len(methods)))
    cmap = plt.get_cmap("viridis").copy()
    cmap.set_bad("lightgrey")
    im = ax.imshow(np.ma.masked_invalid(m), cmap=cmap, aspect="auto")
    for i in range(len(methods)):
        for j in range(len(terrains)):
            ax.text(j, i, "missing" if np.isnan(m[i, j]) else f"{m[i, j]:.0f}", ha="center", va="center",
                    fontsize=7, color="k" if np.isnan(m[i, j]) or m[i, j] > np.nanmean(m) else "w")
    ax.set_xticks(range(len(terrains)), terrains)
    ax.set_yticks(range(len(methods)), methods)
    fig.colorbar(im, ax=ax, label="mean return")
    ax.set_title("Return per method and terrain (paper Table 1)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def cave_bars(runs: list[dict], methods, path: Path) -> None:
    """Fig. 10: success rate and mean time to goal (successful runs) per method."""
    plt = _plt()
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 3.5))
    rate = [np.mean([r["success"] for r in runs if r["method"] == m] or [np.nan]) for m in methods]
    time = [np.mean([r["time_s"] for r in runs if r["method"] == m and r["success"]] or [np.nan]) for m in methods]
    a.bar(methods, rate, color="tab:blue")
    a.set_ylim(0, 1.05)
    a.set_ylabel("success rate")
    b.bar(methods, np.nan_to_num(time), color="tab:orange")
    for i, t in enumerate(time):
        if np.isnan(t):
            b.text(i, 0, "no success", ha="center", va="bottom", rotation=90, fontsize=8)
    b.set_ylabel("time to goal (sim s)")
    for ax in (a, b):
        ax.tick_params(axis="x", rotation=30)
    fig.suptitle(f"Caves {sorted({r['cave_seed'] for r in runs})}: corner to corner")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def com_trajectories(world, runs: dict, plan, path: Path) -> None:
    """Fig. 12: the cave's blocks, the planned path and the CoM trajectories of ``runs``
    ({label: (n, 2) xy})."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(9, 6.5))
    ny, nx = world.blocks.shape
    x0, y0 = world.origin
    ax.imshow(world.blocks != 0, cmap="Greys", origin="lower", alpha=0.6,
              extent=(x0, x0 + nx * world.block, y0, y0 + ny * world.block))
    if len(plan):
        p = np.asarray(plan)
        ax.plot(p[:, 0], p[:, 1], "k--", lw=1.2, label="A* plan")
    for (label, xy), color in zip(runs.items(), ("tab:red", "tab:blue", "tab:green")):
        xy = np.asarray(xy)
        ax.plot(xy[:, 0], xy[:, 1], color=color, lw=1.2, label=label)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def tactile_patterns(patterns: dict, path: Path) -> None:
    """Fig. 2: taxel force over time ({(gait, ground): (time, 207) array}), one panel each."""
    plt = _plt()
    gaits = sorted({g for g, _ in patterns}, key=lambda g: list(dict.fromkeys(k[0] for k in patterns)).index(g))
    grounds = list(dict.fromkeys(w for _, w in patterns))
    fig, axes = plt.subplots(len(grounds), len(gaits), figsize=(3.4 * len(gaits), 3.0 * len(grounds)), squeeze=False,
                             constrained_layout=True)
    vmax = max(float(np.percentile(v, 99)) for v in patterns.values()) or 1.0
    for i, w in enumerate(grounds):
        for j, g in enumerate(gaits):
            ax = axes[i, j]
            im = ax.imshow(patterns[(g, w)].T, aspect="auto", origin="lower", cmap="magma", vmin=0, vmax=vmax,
                           extent=(0, len(patterns[(g, w)]) * 0.02, 0, patterns[(g, w)].shape[1]))
            ax.set_title(f"{g}\n{w}", fontsize=8)
            ax.set_xlabel("time (s)")
            if j == 0:
                ax.set_ylabel("taxel (head to tail)")
    fig.colorbar(im, ax=axes, label="force (N)", shrink=0.8)
    fig.savefig(path, dpi=100)
    plt.close(fig)


def gait_selection(selection: list, names, path: Path, title: str) -> None:
    """The Adaptors' gait per joint over one run: [(t, [gait per joint])]."""
    plt = _plt()
    t = np.array([s[0] for s in selection])
    g = np.array([s[1] for s in selection])
    fig, ax = plt.subplots(figsize=(10, 3))
    cmap = plt.get_cmap("tab10", len(names))
    im = ax.imshow(g.T, aspect="auto", origin="lower", cmap=cmap, vmin=-0.5, vmax=len(names) - 0.5,
                   extent=(t[0], t[-1] + 0.5, 0.5, g.shape[1] + 0.5), interpolation="nearest")
    cb = fig.colorbar(im, ax=ax, ticks=range(len(names)))
    cb.ax.set_yticklabels(names)
    ax.set_xlabel("sim time (s)")
    ax.set_ylabel("joint")
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
