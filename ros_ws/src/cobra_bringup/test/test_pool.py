"""The evaluation's worker pool (cobra_bringup.evaluation.pool)."""

import json

from cobra_bringup.evaluation.pool import by_cell, episodes_json, finished, run_jobs, spawn_pool


def test_every_job_is_done_once_and_said_with_its_count(capsys):
    outs = run_jobs(abs, [-3, 1, -2], 2, lambda out: f"got {out}")
    assert sorted(outs) == [1, 2, 3]
    lines = capsys.readouterr().err.splitlines()
    assert len(lines) == 3 and all(line.startswith(f"[{k}/3] got ") and line.endswith(" s)")
                                   for k, line in enumerate(lines, 1))
    with spawn_pool(1) as pool:
        assert list(finished(pool, abs, [-5], str, "[step] ")) == [5]
    assert capsys.readouterr().err.startswith("[step] [1/1] 5 (")


def test_outputs_are_gathered_by_method_and_terrain_and_written_with_their_episodes():
    cells = by_cell([("a", "T1", [1.0, 3.0]), ("b", "T1", [2.0]), ("a", "T2", [0.0])], sum)
    assert cells == {"a": {"T1": 4.0, "T2": 0.0}, "b": {"T1": 2.0}}
    text = episodes_json("returns", cells, [(100000, 30000), (100001, 30001)], (100000, 100039), library=["x"])
    assert json.loads(text) == {"returns": cells, "library": ["x"], "seeds": [30000, 30001],
                                "terrain_seeds": [100000, 100039], "episodes": [[100000, 30000], [100001, 30001]]}
