"""scripts/train.py on tiny budgets: two Ray workers, the loss falls, a killed worker is
restarted while training goes on, and a killed learner resumes from its checkpoint with its
replay and counters."""

import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from conftest import ROOT

TINY = {"start_steps": 100, "updates_per_step": 1.0, "buffer_size": 5000, "chunk": 25, "sync_every": 25,
        "checkpoint_every": 100, "log_every": 50, "eval_episodes": 1, "eval_every": 100000,
        "sac": {"hidden": [32, 32], "batch_size": 32, "lr": 0.001}}


@pytest.fixture
def tiny_config(tmp_path):
    path = tmp_path / "tiny.yaml"
    path.write_text(yaml.safe_dump({"env": {"id": "CobraCPG-v0", "kwargs": {"tactile": False, "episode_time": 3.0}},
                                    "train": TINY}))
    return path


def train(*args, **kw):
    return subprocess.Popen([sys.executable, str(ROOT / "scripts" / "train.py"), "gaits", "--terrain", "T1",
                             "--no-progress", *map(str, args)], cwd=ROOT, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, **kw)


def rows(run):
    with open(run / "progress.csv") as f:
        return list(csv.DictReader(f))


def descendants(pid: int) -> list[int]:
    """All processes below pid (from /proc), so the test kills a worker of its own run only."""
    children: dict[int, list[int]] = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:                                    # gone meanwhile
            continue
        children.setdefault(int(fields[1]), []).append(int(stat.parent.name))
    out, todo = [], [pid]
    while todo:
        kids = children.get(todo.pop(), [])
        out += kids
        todo += kids
    return out


def cmdline(pid: int) -> str:
    try:
        return (Path("/proc") / str(pid) / "cmdline").read_bytes().replace(b"\0", b" ").decode()
    except OSError:
        return ""


def test_two_ray_workers_loss_falls_and_a_killed_worker_is_restarted(tmp_path, tiny_config):
    run = tmp_path / "run"
    # Killed early in a run long enough for Ray to bring the worker back before the end (a
    # fresh-clone CI once killed it so late, at 700 steps, that the restart was not seen).
    proc = train("--steps", 1500, "--workers", 2, "--config", tiny_config, "--out", run)
    deadline = time.monotonic() + 300
    while not (run / "progress.csv").exists() or len(rows(run)) < 2:      # updates are running
        assert proc.poll() is None and time.monotonic() < deadline, proc.stdout.read()
        time.sleep(0.5)
    workers = [pid for pid in descendants(proc.pid) if cmdline(pid).startswith("ray::RolloutWorker")]
    assert workers, "no Ray rollout worker process found under the training run"
    # the simulators pace training: at Ray's default nice 15 any busy process starved them
    assert [os.getpriority(os.PRIO_PROCESS, pid) for pid in workers] == [0] * len(workers)
    os.kill(workers[0], signal.SIGKILL)
    out, _ = proc.communicate(timeout=600)
    assert proc.returncode == 0, out[-3000:]
    manifest = json.loads((run / "policy" / "manifest.json").read_text())
    assert manifest["steps"] >= 1500 and manifest["workers"] == 2 and manifest["worker_restarts"] >= 1
    losses = [float(r["critic_loss"]) for r in rows(run) if r["critic_loss"] not in ("", "nan")]
    assert len(losses) >= 4 and min(losses[-2:]) < losses[0]
    assert all(float(r["staleness"]) >= 0 for r in rows(run))
    placed = json.loads((run / "workers.json").read_text())          # the run's own cluster, on loopback
    assert placed["address"] is None and [w["node_ip"] for w in placed["workers"]] == ["127.0.0.1"] * 2


def test_killed_learner_resumes_from_its_checkpoint(tmp_path, tiny_config):
    run = tmp_path / "run"
    proc = train("--steps", 100000, "--config", tiny_config, "--out", run, start_new_session=True)
    latest = run / "checkpoints" / "latest"
    deadline = time.monotonic() + 300
    while not latest.exists() or latest.read_text().strip() < "step_000000300":
        assert proc.poll() is None and time.monotonic() < deadline, proc.stdout.read()
        time.sleep(0.3)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait(timeout=30)
    state = json.loads((run / "checkpoints" / latest.read_text().strip() / "state.json").read_text())
    saved_steps, saved_size = state["counters"]["env_steps"], state["replay"]["size"]
    assert saved_steps >= 300 and saved_size == saved_steps
    before = rows(run)
    resumed = train("--steps", saved_steps + 200, "--config", tiny_config, "--out", run, "--resume")
    out, _ = resumed.communicate(timeout=600)
    assert resumed.returncode == 0, out[-3000:]
    after = rows(run)
    steps = [int(r["env_steps"]) for r in after]
    logged = [int(r["env_steps"]) for r in before if int(r["env_steps"]) <= saved_steps]
    assert steps[:len(logged)] == logged and steps == sorted(set(steps))  # the CSV carries on from the checkpoint
    assert steps[-1] == saved_steps + 200
    resumed_rows = [r for r in after[len(logged):] if int(r["env_steps"]) > saved_steps]
    assert resumed_rows and int(resumed_rows[0]["updates"]) > int(before[-1]["updates"]) - 200
    final = json.loads((run / "checkpoints" / (run / "checkpoints" / "latest").read_text().strip()
                        / "state.json").read_text())
    assert final["replay"]["size"] == saved_steps + 200                        # the replay kept its data


def test_a_killed_run_goes_on_elsewhere_from_its_compact_checkpoint(tmp_path, tiny_config):
    """The machine is lost but the committed compact/ is not: --resume-from it in a new run
    folder carries on the counters and the curve, with a sample of the replay."""
    run = tmp_path / "run"
    proc = train("--steps", 100000, "--config", tiny_config, "--out", run, start_new_session=True)
    deadline = time.monotonic() + 300
    state = run / "compact" / "state.json"
    while not state.exists() or json.loads(state.read_text())["counters"]["env_steps"] < 300:
        assert proc.poll() is None and time.monotonic() < deadline, proc.stdout.read()
        time.sleep(0.3)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait(timeout=30)
    saved = tmp_path / "committed"
    import shutil
    shutil.copytree(run / "compact", saved)
    meta = json.loads((saved / "state.json").read_text())
    steps = meta["counters"]["env_steps"]
    assert 0 < meta["replay"]["sample"] <= steps and meta["counters"]["sessions"] == 1
    other = tmp_path / "elsewhere"
    resumed = train("--steps", steps + 100, "--config", tiny_config, "--out", other, "--resume-from", saved)
    out, _ = resumed.communicate(timeout=600)
    assert resumed.returncode == 0, out[-3000:]
    after = [int(r["env_steps"]) for r in rows(other)]
    assert after[0] == 50 and after[-1] == steps + 100 and after == sorted(after)   # the curve goes on
    manifest = json.loads((other / "policy" / "manifest.json").read_text())
    assert manifest["steps"] == steps + 100 and manifest["sessions"] == 2
    bad = train("--steps", 10, "--config", tiny_config, "--out", other, "--resume-from", tmp_path)
    out, _ = bad.communicate(timeout=120)
    assert bad.returncode == 2 and "not a compact checkpoint" in out


def test_the_curriculum_continues_from_the_shipped_library(tmp_path):
    """warmup: auto_library (a next round of the curriculum): every shipped library gait is
    measured on the selection episodes, the best is the teacher and the starting actor, and
    the manifest keeps their returns and the teacher's test return beside the new gait's."""
    cfg = tmp_path / "next.yaml"
    cfg.write_text(yaml.safe_dump({"env": {"id": "CobraCPG-v0", "kwargs": {"tactile": False, "action": "wave",
                                                                           "episode_time": 2.0}},
                                   "train": {**TINY, "warmup": "auto_library",
                                             "sac": {**TINY["sac"], "hidden": [256, 256]}}}))
    run = tmp_path / "run"
    out, _ = train("--steps", 150, "--config", cfg, "--out", run).communicate(timeout=600)
    manifest = json.loads((run / "policy" / "manifest.json").read_text())
    returns = manifest["teacher_returns"]
    assert set(returns) == {f"M{i}" for i in range(1, 7)}, out[-2000:]
    assert manifest["teacher"] == max(returns, key=returns.get)
    assert manifest["teacher"] in manifest["test"] and manifest["selected_step"] is not None


def test_bad_arguments_are_refused(tmp_path):
    bad = subprocess.run([sys.executable, str(ROOT / "scripts" / "train.py"), "gaits", "--terrain", "T7"],
                         cwd=ROOT, capture_output=True, text=True)
    assert bad.returncode == 2 and "curriculum terrains" in bad.stderr
    cfg = tmp_path / "bad.yaml"
    cfg.write_text(yaml.safe_dump({"env": {"id": "CobraCPG-v0"}, "train": {"total_stepz": 5}}))
    bad = subprocess.run([sys.executable, str(ROOT / "scripts" / "train.py"), "gaits", "--terrain", "T1",
                          "--config", str(cfg)], cwd=ROOT, capture_output=True, text=True)
    assert bad.returncode == 2 and "total_stepz" in bad.stderr


@pytest.fixture
def fake_library(tmp_path):
    """Six untrained gait actors in the shipped layout, for the phase-2 trainer; seeded, so that
    a test over them does not depend on what the tests before it drew from torch's RNG."""
    import torch
    from cobra_local_nav.policy_files import save_policy
    from cobra_local_nav.networks import SquashedGaussianActor
    for i in range(1, 7):
        torch.manual_seed(i)
        save_policy(tmp_path / "lib" / f"M{i}", SquashedGaussianActor(21, 6, (8, 8)).state_dict(),
                    {"name": f"M{i}", "kind": "gait", "terrains": [f"T{i}"], "steps": 1, "seed": 0,
                     "final_eval_return": 0.0, "obs_dim": 21, "act_dim": 6, "hidden": [8, 8],
                     "env": {"kwargs": {"action": "wave"}}})
    return tmp_path / "lib"


@pytest.mark.parametrize("arch, workers", [("dec", 2), ("central", 0)])   # Ray's path once, in process once
def test_adaptor_trainer_loss_falls_and_its_checkpoint_reloads(tmp_path, fake_library, arch, workers):
    cfg = yaml.safe_load((ROOT / "ros_ws" / "src" / "cobra_local_nav" / "config" / "train_adaptors_dec.yaml").read_text())
    cfg["env"]["kwargs"].update(library_dir=str(fake_library), terrain=["P1", "P3"], episode_time=3.0)
    cfg["train"].update(adaptors=arch, start_steps=100, critic_warmup=20, buffer_size=2000, chunk=25, sync_every=25,
                        checkpoint_every=100, log_every=50, eval_episodes=1, eval_every=100000,
                        updates_per_step=1.0, discrete={**cfg["train"]["discrete"], "batch_size": 32})
    path = tmp_path / "adaptors.yaml"
    path.write_text(yaml.safe_dump(cfg))
    run = tmp_path / "run"
    base = [sys.executable, str(ROOT / "scripts" / "train.py"), "adaptors", "--no-progress", "--config", str(path),
            "--out", str(run)]
    out = subprocess.run([*base, "--steps", "400", "--workers", str(workers)], cwd=ROOT, capture_output=True, text=True,
                         timeout=900)
    assert out.returncode == 0, (out.stdout + out.stderr)[-3000:]
    manifest = json.loads((run / "policy" / "manifest.json").read_text())
    assert manifest["kind"] == "adaptors" and manifest["actor"] == {"kind": "adaptors", "arch": arch}
    assert manifest["workers"] == workers
    assert manifest["library_sha256"] == {f"M{i}": json.loads((fake_library / f"M{i}" / "manifest.json").read_text())
                                          ["sha256"] for i in range(1, 7)}     # the gaits it chooses among
    losses = [float(r["critic_loss"]) for r in rows(run) if r["critic_loss"] not in ("", "nan")]
    assert len(losses) >= 4 and min(losses[-2:]) < losses[0]
    more = subprocess.run([*base, "--steps", "500", "--resume"], cwd=ROOT, capture_output=True, text=True, timeout=900)
    assert more.returncode == 0, (more.stdout + more.stderr)[-3000:]
    last = rows(run)[-1]
    assert int(last["env_steps"]) == 500 and int(last["updates"]) > 300          # the counters carried on


@pytest.mark.parametrize("name", sorted(p.stem for p in (ROOT / "ros_ws" / "src" / "cobra_local_nav" / "config").glob("train_*.yaml")))
def test_every_training_config_is_valid_and_its_env_runs(name):
    """Each committed training config parses (unknown keys are errors) and its env steps."""
    import numpy as np
    from cobra_local_nav.learning.rollout import make_env
    from cobra_local_nav.learning.trainer import TrainConfig
    raw = yaml.safe_load((ROOT / "ros_ws" / "src" / "cobra_local_nav" / "config" / f"{name}.yaml").read_text())
    assert set(raw) == {"env", "train"}
    TrainConfig.from_dict(raw["train"])
    kwargs = dict(raw["env"]["kwargs"])
    if kwargs.get("base_gait") == "auto":          # train.py measures it: the best scripted gait
        kwargs["base_gait"] = "sidewinding"
    env = make_env({"id": raw["env"]["id"], "kwargs": {**kwargs, "episode_time": 1.0}})
    env.reset(seed=0)
    _, r, *_ = env.step(env.action_space.sample())
    assert np.isfinite(r)


def test_entropy_sweep_trains_each_fraction_and_writes_the_table(tmp_path, fake_library):
    cfg = yaml.safe_load((ROOT / "ros_ws" / "src" / "cobra_local_nav" / "config" / "train_adaptors_dec.yaml").read_text())
    cfg["env"]["kwargs"].update(library_dir=str(fake_library), terrain=["P1"], episode_time=3.0)
    cfg["train"].update(start_steps=50, critic_warmup=5, buffer_size=2000, chunk=25, sync_every=25, log_every=25,
                        eval_episodes=1, discrete={**cfg["train"]["discrete"], "batch_size": 32})
    path = tmp_path / "dec.yaml"
    path.write_text(yaml.safe_dump(cfg))
    table = tmp_path / "sweep.csv"
    out = subprocess.run([sys.executable, str(ROOT / "scripts" / "sweep_entropy.py"), "--config", str(path),
                          "--fractions", "0.1", "0.9", "--learn-steps", "100", "--jobs", "2", "--init-alpha", "0.01",
                          "--out", str(tmp_path / "runs"), "--table", str(table)],
                         cwd=ROOT, capture_output=True, text=True, timeout=900)
    assert out.returncode == 0, (out.stdout + out.stderr)[-3000:]
    rows = list(csv.DictReader(open(table)))
    assert [float(r["fraction"]) for r in rows] == [0.1, 0.9] and all(r["steps"] == "150" for r in rows)
    assert all(r["last_eval_return"] != "" for r in rows)
    ran = yaml.safe_load((tmp_path / "runs" / "f0.9_seed0" / "sweep.yaml").read_text())["train"]["discrete"]
    assert ran["target_entropy_fraction"] == 0.9 and ran["init_alpha"] == 0.01
    bad = subprocess.run([sys.executable, str(ROOT / "scripts" / "sweep_entropy.py"), "--fractions", "1.5"],
                         cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert bad.returncode == 2 and "--fractions" in bad.stderr


def test_a_residual_gait_trains_ships_its_base_and_loads_as_a_gait(tmp_path):
    """action: residual with base_gait auto: the best scripted gait on the selection episodes
    is the base, the manifest keeps it and every candidate's return, the scripted gaits are
    judged in a plain CPG env beside the policy, and the folder loads as a library gait."""
    cfg = tmp_path / "residual.yaml"
    cfg.write_text(yaml.safe_dump({
        "env": {"id": "CobraCPG-v0", "kwargs": {"tactile": False, "action": "residual", "base_gait": "auto",
                                                "episode_time": 2.0}},
        "train": {**TINY, "warmup": "base", "warmup_noise": 0.3, "critic_warmup": 10, "eval_episodes": 2,
                  "sac": {**TINY["sac"], "layer_norm": True, "zero_mean_init": True, "init_log_std": -1.0}}}))
    run = tmp_path / "run"
    proc = train("--steps", 150, "--config", cfg, "--out", run)
    out, _ = proc.communicate(timeout=600)
    assert proc.returncode == 0, out[-3000:]
    m = json.loads((run / "policy" / "manifest.json").read_text())
    assert (m["obs_dim"], m["act_dim"]) == (23, 7) and m["teacher"] == "base"
    assert set(m["teacher_returns"]) == {f"scripted_{g}" for g in ("sidewinding", "lateral_rolling",
                                                                    "helical_rolling", "tumbling")}
    best = max(m["teacher_returns"], key=m["teacher_returns"].get)
    assert m["env"]["kwargs"]["base_gait"] == best.removeprefix("scripted_")
    assert m["env"]["kwargs"]["terrain_seeds"] == [0, 9999]                  # trained on the training fields
    assert {"policy", "scripted_sidewinding"} <= set(m["test"])
    from cobra_local_nav.library import GaitActor
    gait = GaitActor(run / "policy")
    assert gait.residual is not None and gait.residual.gait_name == m["env"]["kwargs"]["base_gait"]


def test_a_wave_search_exports_as_a_policy_that_evaluate_runs(tmp_path):
    """train.py wave on a tiny budget, then --export: the search's wave as a policy folder (no
    network) that /local_nav's library loads; the export refuses a chain whose order is wrong,
    and its options are checked."""
    def wave(*args):
        return subprocess.run([sys.executable, str(ROOT / "scripts" / "train.py"), "wave", *map(str, args)],
                              cwd=ROOT, capture_output=True, text=True, timeout=600)
    first = wave("--terrain", "T1", "--base", "sidewinding", "--generations", 1, "--popsize", 2, "--episodes", 1,
                 "--out", tmp_path / "a")
    assert first.returncode == 0, first.stderr[-2000:]
    second = wave("--terrain", "T1", "--base", "sidewinding", "--generations", 1, "--popsize", 2, "--episodes", 1,
                  "--x0", tmp_path / "a" / "result.json", "--seed", 1, "--out", tmp_path / "b")
    assert second.returncode == 0, second.stderr[-2000:]
    done = wave("--export", "wave_T1", "--searches", tmp_path / "a", tmp_path / "b", "--out", tmp_path / "wave_T1")
    assert done.returncode == 0, done.stderr[-2000:]
    m = json.loads((tmp_path / "wave_T1" / "manifest.json").read_text())
    assert m["kind"] == "gait" and m["env"]["kwargs"]["action"] == "steered_wave" and len(m["searches"]) == 2
    assert m["episodes"] == 3 + 4 and m["steps"] > 0 and m["wall_s"] > 0
    from cobra_local_nav.library import GaitActor
    assert GaitActor(tmp_path / "wave_T1").actor is None
    bad = wave("--export", "w", "--searches", tmp_path / "b", tmp_path / "a")
    assert bad.returncode == 2 and "not carried on" in bad.stderr
    from cobra_local_nav.learning.wave_search import load_wave
    base, x = load_wave(tmp_path / "wave_T1")              # a wave policy folder is an --x0 too
    assert base == "sidewinding" and x.tolist() == json.loads((tmp_path / "b" / "result.json").read_text())["x"]
    with pytest.raises(ValueError, match="not a steered wave"):
        load_wave(ROOT / "ros_ws" / "src" / "cobra_local_nav" / "policies" / "residual_T1")
    bad = wave("--export", "w")
    assert bad.returncode == 2 and "--searches" in bad.stderr
    bad = wave("--export", "w", "--searches", tmp_path / "a", "--terrain", "T1")
    assert bad.returncode == 2 and "--terrain" in bad.stderr
    bad = wave("--terrain", "P9", "--base", "sidewinding")          # a search runs on T1.. or P1.. alone
    assert bad.returncode == 2 and "curriculum or phase-2 terrain" in bad.stderr and "'P6'" in bad.stderr
