"""The in-process cave evaluation (cobra_bringup.evaluation.caves, evaluate.py caves)."""

import json
from pathlib import Path

import numpy as np
import pytest

from conftest import ROOT, run_script

from cobra_bringup.evaluation.caves import InProcessStack, cave_table, corners
from cobra_sim.worlds import make_world


def neighbour_goal(world, start):
    """The centre of a free block next to the start's (4 m away): a goal a gait reaches."""
    r, c = world.block_of(*start)
    for dr, dc in ((0, 1), (1, 0), (0, -1), (-1, 0)):
        if 0 <= r + dr < world.blocks.shape[0] and 0 <= c + dc < world.blocks.shape[1] \
                and world.blocks[r + dr, c + dc] == 0:
            return world.block_center(r + dr, c + dc)
    raise AssertionError("no free neighbour block")


def test_the_same_cave_and_policy_give_the_same_run_twice():
    start, goal = corners(make_world("cave", "T1", 1))
    a, b = (InProcessStack(1, "scripted_sidewinding", start, goal).run(4.0) for _ in range(2))
    assert len(a.trajectory) == 81 and a.trajectory == b.trajectory and a.path_m == b.path_m > 0.5


def test_a_cave_run_takes_planner_parameters_in_place_of_the_packages():
    start, goal = corners(make_world("cave", "T1", 1))
    assert InProcessStack(1, "scripted_sidewinding", start, goal).nav.config.pass_beyond is False
    stack = InProcessStack(1, "scripted_sidewinding", start, goal, {"pass_beyond": True, "replan_distance": 5.0})
    assert stack.nav.config.pass_beyond is True and stack.nav.config.replan_distance == 5.0


def test_a_run_that_does_not_arrive_in_time_counts_as_failed_and_one_that_does_succeeds():
    world = make_world("cave", "T1", 0)
    start, far = corners(world)
    late = InProcessStack(0, "scripted_sidewinding", start, far).run(2.0)
    assert not late.success and late.reason == "time limit" and late.time_s == 2.0
    near = InProcessStack(0, "scripted_sidewinding", start, neighbour_goal(world, start)).run(120.0)
    assert near.success and near.reason == "goal reached" and 0 < near.time_s < 120
    assert np.hypot(near.trajectory[-1][1] - near.goal[0], near.trajectory[-1][2] - near.goal[1]) < 1.0
    rows = [near.summary(), late.summary()]
    table = cave_table(rows, ["scripted_sidewinding", "cpg"])
    assert "| scripted_sidewinding | 1/2 |" in table and "| cpg | missing |" in table


def test_evaluate_caves_json_and_bad_args(tmp_path):
    out = run_script("evaluate.py", "caves", "--methods", "scripted_sidewinding", "--cave-seeds", "2",
                     "--time-limit", "3", "--workers", "1", "--out", tmp_path, "--json")
    assert out.returncode == 0, out.stderr
    runs = json.loads(out.stdout)["runs"]
    assert [(r["cave_seed"], r["method"], r["success"], r["time_s"]) for r in runs] == \
        [(2, "scripted_sidewinding", False, 3.0)]
    assert set(runs[0]) == {"cave_seed", "method", "success", "time_s", "path_m", "falls"}
    traj = np.loadtxt(Path(tmp_path) / "scripted_sidewinding_cave2.csv", delimiter=",", skiprows=1)
    assert traj.shape[1] == 5 and traj[0, 0] == 0.0
    bad = run_script("evaluate.py", "caves", "--methods", "adaptive_softmax")
    assert bad.returncode == 2 and "not cave methods" in bad.stderr
    bad = run_script("evaluate.py", "caves", "--time-limit", "0")
    assert bad.returncode == 2 and "--time-limit" in bad.stderr
    bad = run_script("evaluate.py", "caves", "--planner-param", "pass_beyond=1")
    assert bad.returncode == 2 and "pass_beyond: expected a bool" in bad.stderr
    bad = run_script("evaluate.py", "speed", "--planner-param", "pass_beyond=true")
    assert bad.returncode == 2 and "--planner-param is for caves" in bad.stderr


@pytest.fixture
def patched_caves(tmp_path, monkeypatch):
    """A draft worlds.yaml (COBRA_WORLDS) whose cave floors have 4 m patches of T1 and T6."""
    import yaml
    from cobra_sim import worlds
    cfg = worlds.world_config()
    cfg["cave"]["patches"] = {"patch": 4.0, "level": ["T1", "T6"]}
    (tmp_path / "draft.yaml").write_text(yaml.safe_dump(cfg))
    monkeypatch.setenv(worlds.WORLDS_ENV, str(tmp_path / "draft.yaml"))
    worlds._config_text.cache_clear()
    worlds._checked_config.cache_clear()
    yield tmp_path / "draft.yaml"
    monkeypatch.delenv(worlds.WORLDS_ENV)
    worlds._config_text.cache_clear()
    worlds._checked_config.cache_clear()


def test_the_cave_oracles_choose_the_gait_of_the_patch_under_each_joint_or_the_body(patched_caves):
    from cobra_local_nav.learning.oracle import kind_at_com, kinds_at_joints
    world = make_world("cave", "T1", 0)
    start, goal = corners(world)
    gait = {"T1": 0, "T6": 5}           # residual_T1 and residual_T6 in the shipped adaptive's library
    for method in ("oracle_joint", "oracle"):
        stack = InProcessStack(0, method, start, goal)
        run = stack.run(3.0)
        assert run.reason == "time limit" and run.path_m > 0.05 and len(run.selection) == 7
        assert all(set(g) <= {0, 5} for _, g in run.selection)
        base = stack.core.policy.base
        want = [gait[k] for k in kinds_at_joints(base)] if method == "oracle_joint" else [gait[kind_at_com(base)]] * 11
        assert stack.core.policy.choose(None, None).tolist() == want
    out = run_script("evaluate.py", "caves", "--methods", "oracle_joint", "--cave-seeds", "0", "--time-limit", "1",
                     "--workers", "1", "--out", patched_caves.parent / "runs", "--json")
    assert out.returncode == 0 and json.loads(out.stdout)["runs"][0]["method"] == "oracle_joint", out.stderr


def test_the_cave_oracles_need_patches():
    world = make_world("cave", "T1", 0)
    with pytest.raises(ValueError, match="no patches"):
        InProcessStack(0, "oracle", *corners(world))
    bad = run_script("evaluate.py", "caves", "--methods", "oracle")
    assert bad.returncode == 2 and "need cave floors with patches" in bad.stderr


@pytest.mark.parametrize("policy", ["scripted_sidewinding", "M4", "adaptive", "rj"])
def test_the_in_process_run_is_the_ros_stacks_run(tmp_path, policy):
    """The same cave, start, goal and policy through run_stack.py (lockstep) and in process:
    the CoM positions agree to the trajectory file's 12 digits. The learned policies read the
    IMU (and the Adaptors the taxels) stamped t, whichever topic arrived first at /local_nav;
    rj decides every 0.1 s, its own policy step."""
    from cobra_bringup.evaluation.caves import ros_check
    check = ros_check(0, policy, 3.0, tmp_path / "ros", ROOT / "scripts" / "run_stack.py")
    assert check["rows"] >= 30 and check["times"][-1] >= 2.9, check["ros_output"]
    assert check["max_gap_m"] < 1e-6 and check["apart_from_s"] is None
    # It moved: the CoM's path, not its net displacement (decSAC's first seconds on cave 0
    # went 0.08 m net in a fresh-clone CI: the gaits start from rest, and it turns first).
    xy = np.asarray(check["ros_xy"])
    assert np.linalg.norm(np.diff(xy, axis=0), axis=1).sum() > 0.1


def test_evaluate_all_quick_writes_a_well_formed_report(tmp_path):
    """The whole evaluation, small: REPORT.md has every section, its header names the command
    and the commit, each figure it links exists, and the results are kept as JSON."""
    import re
    out = run_script("evaluate.py", "all", "--quick", "--workers", "2", "--report", tmp_path)
    assert out.returncode == 0, out.stderr[-3000:]
    text = (tmp_path / "REPORT.md").read_text()
    for section in ("Generalization", "Training curves", "Cave navigation", "CoM trajectory", "Tactile patterns",
                    "Simulator speed"):
        assert section in text
    assert "python3 scripts/evaluate.py all --quick" in text and re.search(r"at commit [0-9a-f]{12}[ ,]", text)
    figures = re.findall(r"\]\((figures/[^)]+)\)", text)
    assert len(figures) == 6 and all((tmp_path / f).stat().st_size > 5000 for f in figures)
    assert "| scripted_sidewinding |" in text and "paper: MuJoCo (its Table 3)" in text
    results = json.loads((tmp_path / "evaluation.json").read_text())
    assert results["caves"]["runs"][0]["time_s"] == 20.0 and results["ros_check"]["max_gap_m"] < 1e-6


def test_the_tables_and_claims_show_missing_cells_as_missing():
    from cobra_bringup.evaluation.generalization import table
    from cobra_bringup.evaluation.report import claims
    returns = {"M1": {"T1": {"mean": 50.0, "std": 5.0, "n": 10}}, "adaptive": {"T7": {"mean": 30.0, "std": 1.0, "n": 10}}}
    text = table(returns, ["M1", "adaptive", "dr"], ["T1", "T7"])
    assert "| M1 | 50.0 ± 5.0 | missing |" in text and "| dr | missing | missing |" in text
    said = "\n".join(claims(returns, None))
    assert "Diagonal of M1-M6**: 6 of T1-T6 lack a cell" in said          # T1 has M1 alone
    assert "T7, Ours / DR and Ours / best Mi**: missing cells, not decided" in said
    assert "reproduced" not in said.replace("not reproduced", "")


def test_evaluate_speed_and_tactile_steps(tmp_path):
    speed = run_script("evaluate.py", "speed", "--quick", "--json")
    assert speed.returncode == 0, speed.stderr
    assert set(json.loads(speed.stdout)["rtf"]) == {"terrain", "cave"}
    table = run_script("evaluate.py", "speed", "--quick")
    assert "paper: MuJoCo (its Table 3) | 110.3" in table.stdout
    tactile = run_script("evaluate.py", "tactile", "--quick", "--report", tmp_path)
    assert tactile.returncode == 0, tactile.stderr
    assert (tmp_path / "figures" / "tactile_patterns.png").stat().st_size > 5000


def test_the_claims_count_only_leads_of_two_paired_standard_errors():
    """The diagonal holds on a terrain by the mean, and counts as reproduced only where Mi
    leads the runner-up by 2 paired standard errors over at least 40 episodes."""
    import numpy as np
    from cobra_local_nav.learning.episodes import summary
    from cobra_bringup.evaluation.report import claims
    rng = np.random.default_rng(0)
    noise = rng.normal(0.0, 10.0, 40)
    returns = {}
    for j in range(1, 7):
        for i in range(1, 7):
            gap = {1: 20.0, 2: 20.0, 3: 20.0, 4: 20.0, 5: 0.5, 6: -5.0}[i] if i == j else 0.0
            returns.setdefault(f"M{j}", {})[f"T{i}"] = summary(50.0 + gap + noise + rng.normal(0.0, 1.0, 40))
    said = "\n".join(claims(returns, None))
    assert "5 of 6 terrains by the mean, 4 of 6 by 2 paired standard errors" in said and "not reproduced" in said
