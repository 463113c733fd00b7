"""The user-facing scripts, run as a user runs them."""

import json

import mujoco
import numpy as np

from conftest import ROOT, run_script


def test_export_model_loads_in_stock_mujoco(tmp_path):
    out = tmp_path / "cobra.xml"
    result = run_script("export_model.py", "--out", out, "--terrain", "T3", "--terrain-seed", 2)
    assert result.returncode == 0, result.stderr
    model = mujoco.MjModel.from_xml_path(str(out))
    assert model.njnt == 12 and model.nu == 11 and model.nbody == 13
    data = mujoco.MjData(model)
    mujoco.mj_step(model, data, nstep=50)
    assert np.all(np.isfinite(data.qpos))


def test_export_touch_reference_and_bad_args(tmp_path):
    result = run_script("export_model.py", "--out", tmp_path / "t.xml", "--touch-reference")
    assert result.returncode == 0, result.stderr
    assert mujoco.MjModel.from_xml_path(str(tmp_path / "t.xml")).nsensor == 3 + 207
    bad = run_script("export_model.py", "--out", tmp_path / "x.xml", "--terrain", "T42")
    assert bad.returncode != 0 and "unknown preset 'T42'" in bad.stderr


def test_bench_sim_json_shape():
    result = run_script("bench.py", "sim", "--json", "--seconds", "0.5", "--repeats", "1")
    assert result.returncode == 0, result.stderr
    out = json.loads(result.stdout)
    assert set(out["rtf"]["terrain"]) == {"0", "50", "100", "150", "200", "207"}
    assert set(out["rtf"]["cave"]) == {"0", "207"}
    assert set(out["touch_reference_rtf"]) == {"terrain", "cave"}
    # a ratio of timings: its value is for the benchmark to report, not for a test to judge
    assert out["env_overhead"] > 0 and set(out["env_overhead_per_gait"]) == {
        "sidewinding", "lateral_rolling", "helical_rolling", "tumbling"}
    assert all(v > 0 for row in out["rtf"].values() for v in row.values())


def test_sim_demo_writes_png(tmp_path):
    result = run_script("sim_demo.py", "--seconds", "2", "--gait", "lateral_rolling", "--terrain", "T2",
                        "--out", tmp_path, "--no-video")
    assert result.returncode == 0, result.stderr
    png = tmp_path / "T2_seed0_lateral_rolling.png"
    assert png.exists() and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    bad = run_script("sim_demo.py", "--gait", "moonwalk", "--out", tmp_path)
    assert bad.returncode != 0 and "unknown preset 'moonwalk'" in bad.stderr


def test_export_cave_with_traversability_map(tmp_path):
    import yaml
    result = run_script("export_model.py", "--out", tmp_path / "cave.xml", "--world", "cave",
                        "--cave-seed", 3, "--map", tmp_path / "cave3.yaml")
    assert result.returncode == 0, result.stderr
    meta = yaml.safe_load((tmp_path / "cave3.yaml").read_text())
    assert meta["resolution"] == 0.5 and meta["image"] == "cave3.pgm" and meta["mode"] == "scale"
    header, _, pixels = (tmp_path / "cave3.pgm").read_bytes().partition(b"255\n")
    assert header.split()[1:3] == [b"310", b"204"] and len(pixels) == 310 * 204
    assert min(pixels) == 0 and max(pixels) > 200      # walls black, open floor light
    model = mujoco.MjModel.from_xml_path(str(tmp_path / "cave.xml"))
    assert model.hfield_nrow[0] == 1021 and model.hfield_ncol[0] == 1551


def test_bench_stack_json_shape():
    result = run_script("bench.py", "stack", "--json", "--seconds", "3", timeout=300)
    assert result.returncode == 0, result.stderr[-3000:]
    out = json.loads(result.stdout)
    assert out["lockstep_rtf"] > 0          # a shape test: the rates are bench.py's to report
    assert set(out["realtime"]) >= {"deadline_miss_ratio", "latency_ms_p50", "latency_ms_p99"}
    assert set(out["cpu_percent"]) == {"cobra_sim", "joint_ctrl", "local_nav", "planner"}
    # both executors ran the same lockstep stack to the end
    assert set(out["lockstep_rtf_by_executor"]) == {"events", "single"}
    assert all(v > 0 for v in out["lockstep_rtf_by_executor"].values())


def test_bench_planner_json_shape():
    result = run_script("bench.py", "planner", "--json", "--repeats", "1", timeout=300)
    assert result.returncode == 0, result.stderr[-3000:]
    out = json.loads(result.stdout)
    assert [c["seed"] for c in out["caves"]] == [0, 1, 2, 3, 4]
    for cave in out["caves"]:
        assert set(cave) >= {"seed", "block_ms", "costmap_ms", "expanded", "dijkstra_ms"}
        assert cave["optimal"] and cave["expanded"] <= cave["dijkstra_expanded"]
    assert out["block_ms_max"] == max(c["block_ms"] for c in out["caves"])


def test_compare_sb3_writes_both_curves(tmp_path):
    import csv
    result = run_script("compare_sb3.py", "--steps", "300", "--start-steps", "100", "--eval-every", "150",
                        "--eval-episodes", "1", "--seeds", "0", "--out", tmp_path, timeout=600)
    assert result.returncode == 0, result.stderr[-3000:]
    rows = list(csv.DictReader(open(tmp_path / "sac_vs_sb3_Pendulum-v1.csv")))
    assert {r["algo"] for r in rows} == {"ours", "sb3"} and {r["env_steps"] for r in rows} == {"150", "300"}
    assert (tmp_path / "sac_vs_sb3_Pendulum-v1.png").exists()
    bad = run_script("compare_sb3.py", "--steps", "10", "--start-steps", "100")
    assert bad.returncode == 2 and "--start-steps" in bad.stderr


def test_evaluate_generalization_json_and_bad_args(tmp_path):
    """Two shipped gaits, a scripted one, a CMA-ES wave and a shipped wave on one terrain, 2
    episodes: the JSON shape, the same seeds give the same numbers, a wave with no correction
    is its gait, and the shipped wave_T3 scores what its search's result does."""
    from cobra_local_nav.library import GaitActor, policies_dir
    wave, shipped = tmp_path / "result.json", tmp_path / "wave_T3.json"
    wave.write_text(json.dumps({"config": {"base_gait": "sidewinding"}, "x": [0.0] * 7}))
    x = GaitActor(policies_dir() / "wave_T3").wave
    shipped.write_text(json.dumps({"config": {"base_gait": "lateral_rolling"}, "x": x.tolist()}))
    args = ("generalization", "--methods", "M1", "scripted_sidewinding", "wave_T3", "--terrains", "T1",
            "--episodes", "2", "--workers", "2", "--wave", f"W={wave}", "--wave", f"S={shipped}", "--json")
    first, second = run_script("evaluate.py", *args), run_script("evaluate.py", *args)
    assert first.returncode == 0, first.stderr
    out = json.loads(first.stdout)
    assert set(out["returns"]) == {"M1", "scripted_sidewinding", "wave_T3", "W", "S"}
    assert out["returns"]["M1"]["T1"]["n"] == 2
    assert out["returns"]["W"]["T1"]["returns"] == out["returns"]["scripted_sidewinding"]["T1"]["returns"]
    assert out["returns"]["S"]["T1"]["returns"] == out["returns"]["wave_T3"]["T1"]["returns"]
    assert json.loads(second.stdout)["returns"] == out["returns"]
    bad = run_script("evaluate.py", "generalization", "--methods", "M9")
    assert bad.returncode == 2 and "unknown ['M9']" in bad.stderr
    bad = run_script("evaluate.py", "generalization", "--wave", f"M1={wave}")
    assert bad.returncode == 2 and "a NAME of its own" in bad.stderr


def test_plot_learning_writes_the_figure(tmp_path):
    out = tmp_path / "curves.png"
    result = run_script("plot_learning.py", "--out", out)
    assert result.returncode == 0, result.stderr
    assert out.stat().st_size > 10_000


def test_evaluate_mixing_reports_one_hot_adaptors():
    """The ablation's measure: the shipped one-hot Adaptors put all weight on one gait per joint."""
    out = run_script("evaluate.py", "mixing", "--methods", "adaptive", "--terrains", "P1", "--episodes", "1",
                     "--workers", "1", "--json")
    assert out.returncode == 0, out.stderr
    cell = json.loads(out.stdout)["mixing"]["adaptive"]["P1"]
    assert cell["entropy_over_log_m"] == 0.0 and cell["max_weight"] == 1.0 and cell["n"] == 1
    assert len(cell["returns"]) == 1 and cell["returns"][0] == cell["return"]    # each episode's: paired
    bad = run_script("evaluate.py", "mixing", "--methods", "M1")
    assert bad.returncode == 2 and "the Adaptors" in bad.stderr


def test_evaluate_touch_runs_the_adaptors_with_touch_and_with_its_mean():
    """The touch ablation: the same episodes as they are and with the taxel history at its mean."""
    out = run_script("evaluate.py", "touch", "--methods", "adaptive", "--terrains", "P1", "--episodes", "2",
                     "--workers", "1", "--json")
    assert out.returncode == 0, out.stderr
    got = json.loads(out.stdout)
    cell = got["touch"]["adaptive"]["P1"]
    assert len(cell["as_is"]) == len(cell["mean_touch"]) == 2 and len(got["episodes"]) == 2
    from cobra_bringup.evaluation.generalization import touch_table
    assert "| adaptive | P1 |" in touch_table(got["touch"], ["adaptive"], ["P1"])
    bad = run_script("evaluate.py", "touch", "--methods", "M1")
    assert bad.returncode == 2 and "the Adaptors" in bad.stderr


def test_touch_probe_scores_each_input_against_the_majority(tmp_path, monkeypatch):
    """touch_probe.py on a draft patchwork, a few steps: every input and target gets a held-out
    accuracy beside its majority rate; bad arguments are refused with the reason."""
    import yaml
    cfg = yaml.safe_load((ROOT / "ros_ws/src/cobra_sim/config/worlds.yaml").read_text())
    cfg["adaptation_terrains"] = {"X1": {"description": "T1 and T6 patches", "patch": 4.0, "level": ["T1", "T6"]}}
    (tmp_path / "draft.yaml").write_text(yaml.safe_dump(cfg))
    monkeypatch.setenv("COBRA_WORLDS", str(tmp_path / "draft.yaml"))
    out = run_script("touch_probe.py", "--steps", "20", "--val-steps", "10", "--epochs", "1", "--workers", "2", "--json")
    assert out.returncode == 0, out.stderr
    got = json.loads(out.stdout)
    assert got["terrains"] == ["X1"] and got["steps"] == {"train": 20, "val": 10}
    assert all(0 <= got[i][t]["accuracy"] <= 1 for i in ("joint_skin", "whole_skin", "state") for t in ("kind", "descent"))
    from cobra_bringup.evaluation.touch_probe import probe_table
    assert "| joint_skin | kind |" in probe_table(got)
    bad = run_script("touch_probe.py", "--terrains", "Z9")
    assert bad.returncode == 2 and "--terrains" in bad.stderr
    bad = run_script("touch_probe.py", "--noise", "2")
    assert bad.returncode == 2 and "--noise" in bad.stderr


def test_evaluate_patches_measures_each_gait_against_the_oracle(tmp_path, monkeypatch):
    """evaluate.py patches on a draft patchwork (COBRA_WORLDS), 2 episodes: every gait of the
    library, both oracles and the tilt switch get a cell on the same episodes, and the premise
    table reads them;
    a terrain that is no phase-2 terrain is refused."""
    import yaml
    cfg = yaml.safe_load((ROOT / "ros_ws/src/cobra_sim/config/worlds.yaml").read_text())
    cfg["adaptation_terrains"] = {"X1": {"description": "T6 and T5 patches", "patch": 4.0, "level": ["T6"],
                                         "descent": ["T5"], "descent_fraction": 0.5, "goal": "downhill"}}
    (tmp_path / "draft.yaml").write_text(yaml.safe_dump(cfg))
    monkeypatch.setenv("COBRA_WORLDS", str(tmp_path / "draft.yaml"))
    lib = ("wave_T5", "residual_T6")                  # the tilt switch's two gaits: it gets a cell too
    out = run_script("evaluate.py", "patches", "--library", *lib, "--episodes", "2", "--workers", "2", "--json")
    assert out.returncode == 0, out.stderr
    got = json.loads(out.stdout)
    assert set(got["returns"]) == {*lib, "oracle", "oracle_joint", "tilt_switch", "skin_switch", "skin_joint_switch"} and got["library"] == list(lib)
    assert all(c["X1"]["n"] == 2 for c in got["returns"].values())
    from cobra_bringup.evaluation.patches import premise_table
    assert "| X1 | oracle" in premise_table(got["returns"], lib, ["X1"])      # what the table mode prints
    bad = run_script("evaluate.py", "patches", "--terrains", "T1")
    assert bad.returncode == 2 and "--terrains" in bad.stderr
    bad = run_script("evaluate.py", "patches", "--methods", "M1")
    assert bad.returncode == 2 and "--library gaits" in bad.stderr
