"""The evaluation's jobs on worker processes (scripts/evaluate.py's steps and run_all): each
job (a cell of episodes, a cave run) runs in a spawned process, each finished one is said on
stderr with its count and the wall time so far, and the outputs are gathered by method and
terrain. The seeds that pair the episodes are the jobs' own, so the order in which the
workers finish changes nothing."""

from __future__ import annotations

import json
import multiprocessing as mp
import sys
import time
from typing import Callable, Iterable, Iterator


def spawn_pool(workers: int):
    """A pool of ``workers`` fresh processes (spawn: no state forked from the parent)."""
    return mp.get_context("spawn").Pool(workers)


def finished(pool, worker: Callable, jobs: list, say: Callable[[object], str], prefix: str = "") -> Iterator:
    """``worker(job)`` for every job on ``pool``, each output as soon as it is done (in any
    order), after a line ``PREFIX[k/n] say(output) (t s)`` on stderr."""
    t0 = time.monotonic()
    for k, out in enumerate(pool.imap_unordered(worker, jobs), 1):
        print(f"{prefix}[{k}/{len(jobs)}] {say(out)} ({time.monotonic() - t0:.0f} s)", file=sys.stderr, flush=True)
        yield out


def run_jobs(worker: Callable, jobs: list, workers: int, say: Callable[[object], str]) -> list:
    """Every job's output on a pool of its own, in the order they finish."""
    with spawn_pool(workers) as pool:
        return list(finished(pool, worker, jobs, say))


def by_cell(outs: Iterable[tuple], value: Callable = lambda out: out) -> dict:
    """{method: {terrain: value(out)}} of (method, terrain, out) outputs."""
    results: dict = {}
    for method, terrain, out in outs:
        results.setdefault(method, {})[terrain] = value(out)
    return results


def episodes_json(key: str, results: dict, seeds: list, terrain_seeds, **more) -> str:
    """The --json output of a step over paired episodes: its results under ``key``, then
    ``more``, the first and last reset seed, the fields' range and every (field, reset seed)."""
    return json.dumps({key: results, **more, "seeds": [seeds[0][1], seeds[-1][1]],
                       "terrain_seeds": list(terrain_seeds), "episodes": seeds}, indent=1)
