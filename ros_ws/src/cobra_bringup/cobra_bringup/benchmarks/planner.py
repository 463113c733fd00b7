"""A* across five caves beside a plain heapq Dijkstra."""

from __future__ import annotations

import statistics
import time

def corner_to_corner(world):
    """Free block centres nearest the cave's (0, 0) corner and its opposite corner."""
    import numpy as np
    rows, cols = np.nonzero(world.blocks == 0)
    centres = np.array([world.block_center(r, c) for r, c in zip(rows, cols)])
    sx, sy = world.size
    pick = lambda x, y: tuple(centres[np.argmin(np.hypot(centres[:, 0] - x, centres[:, 1] - y))])  # noqa: E731
    return pick(0.0, 0.0), pick(sx, sy)


def bench_planner(args) -> dict:
    """A* corner to corner on the block grid and on the 0.5 m costmap of caves 0-4, beside a
    plain heapq Dijkstra on the same costmap (medians of --repeats)."""
    from cobra_planner.costmap import Costmap, block_grid, inflate, traversal
    from cobra_planner.grid_astar import astar, dijkstra
    from cobra_planner.navigator import NavConfig
    from cobra_sim.worlds import make_cave
    cfg, caves = NavConfig(), []
    for seed in range(5):
        world = make_cave(seed)
        grid = world.traversability_grid()
        raw = Costmap.from_occupancy(grid["resolution"], grid["origin"], grid["width"], grid["height"], grid["data"])
        costmap = inflate(raw, cfg.robot_half_width, cfg.inflation_radius, cfg.cost_scaling)
        blocks = block_grid(costmap, cfg.block_size)
        start, goal = corner_to_corner(world)
        row = {"seed": seed, "start": [float(v) for v in start], "goal": [float(v) for v in goal],
               "cells": int(costmap.cost.size)}
        for name, g in (("block", blocks), ("costmap", costmap)):
            trav = traversal(g, cfg.cost_weight)
            astar(trav, g.cell_of(*start), g.cell_of(*goal))          # compiled before timing
            times = []
            for _ in range(args.repeats):
                t = time.perf_counter()
                result = astar(trav, g.cell_of(*start), g.cell_of(*goal))
                times.append(time.perf_counter() - t)
            row[f"{name}_ms"] = round(1e3 * statistics.median(times), 3)
            row[f"{name}_expanded"] = result.expanded
            row[f"{name}_path_m"] = round(float(sum(
                ((a - b) ** 2).sum() ** 0.5 for a, b in zip(result.cells[:-1], result.cells[1:]))) * g.resolution, 1)
        t = time.perf_counter()
        cost, expanded = dijkstra(trav, costmap.cell_of(*start), costmap.cell_of(*goal))
        row["dijkstra_ms"] = round(1e3 * (time.perf_counter() - t), 1)
        row["dijkstra_expanded"] = expanded
        row["expanded"] = row["costmap_expanded"]
        row["optimal"] = bool(abs(cost - result.cost) <= 1e-9 * cost)
        caves.append(row)
    return {"caves": caves, "block_ms_max": max(c["block_ms"] for c in caves),
            "costmap_ms_max": max(c["costmap_ms"] for c in caves)}


def print_planner(out: dict) -> None:
    print("A* corner to corner (median time), beside a plain heapq Dijkstra on the same 0.5 m costmap")
    print(f"{'cave':>4} {'block ms':>9} {'costmap ms':>11} {'expanded':>9} {'path m':>7} "
          f"{'Dijkstra ms':>12} {'Dij. expanded':>14} {'speed-up':>9}  same cost")
    for c in out["caves"]:
        print(f"{c['seed']:>4} {c['block_ms']:9.3f} {c['costmap_ms']:11.2f} {c['expanded']:9d} "
              f"{c['costmap_path_m']:7.1f} {c['dijkstra_ms']:12.1f} {c['dijkstra_expanded']:14d} "
              f"{c['dijkstra_ms'] / c['costmap_ms']:8.0f}x  {c['optimal']}")
    print(f"max: block grid {out['block_ms_max']:.3f} ms (target < 5), costmap {out['costmap_ms_max']:.2f} ms "
          "(target < 100; Nav2 Smac 2D: 243 ms for a 75 m path, its README)")
