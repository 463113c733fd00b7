"""The touch probe (cobra_bringup.evaluation.touch_probe): a joint's features read its own two
links' taxels and nothing else, the classifier learns what its inputs tell and no more, and a
collection on a patchwork labels each joint with the terrain under it."""

import numpy as np
import pytest

from cobra_bringup.evaluation.touch_probe import STATE_DIM, fit_probe, joint_features, probe


def layout(n_links=4, per_link=3):
    from cobra_local_nav.networks import joint_taxels
    link = np.repeat(np.arange(n_links), per_link)
    return link, joint_taxels(link, n_links - 1)


def test_a_joint_reads_its_two_links_only():
    link, groups = layout()
    H, T = 5, link.size
    rng = np.random.default_rng(0)
    obs = np.concatenate([rng.normal(size=(2, STATE_DIM)), rng.uniform(0, 5, (2, H * T))], 1).astype(np.float32)
    f = joint_features(obs, groups, H, T)
    assert f.shape == (2, 3, 4 * groups.shape[1])
    touched = obs.copy()
    taxels = touched[:, STATE_DIM:].reshape(2, H, T)
    taxels[:, :, link == 3] += 10.0                    # the tail link: joint 2's, not joints 0 and 1's
    g = joint_features(touched, groups, H, T)
    assert np.array_equal(f[:, :2], g[:, :2]) and not np.allclose(f[:, 2], g[:, 2])
    state = obs.copy()
    state[:, :STATE_DIM] = 0.0
    assert np.array_equal(joint_features(state, groups, H, T), f)          # the state is not touch
    silent = np.zeros_like(obs)
    s = joint_features(silent, groups, H, T)
    assert (s == 0).all()                              # no contact: every summary 0


def test_the_classifier_tells_what_its_input_tells_and_no_more():
    rng = np.random.default_rng(1)
    x = rng.normal(size=(2000, 6))
    y = (x[:, 0] > 0.5).astype(int)                     # told by feature 0; class 0 the majority
    fit = fit_probe(x[:1500], y[:1500], x[1500:], y[1500:], epochs=20)
    assert fit["accuracy"] > 0.97 and fit["majority"] == pytest.approx((y[1500:] == 0).mean())
    noise = rng.integers(0, 2, 2000) * (rng.random(2000) < 0.7)          # labels the input does not hold
    fit = fit_probe(x[:1500], noise[:1500], x[1500:], noise[1500:], epochs=20)
    assert fit["accuracy"] <= fit["majority"] + 0.05
    again = fit_probe(x[:1500], noise[:1500], x[1500:], noise[1500:], epochs=20)
    assert again["accuracy"] == fit["accuracy"]                          # seeded


@pytest.fixture
def draft(tmp_path, monkeypatch):
    """A draft worlds.yaml (COBRA_WORLDS) with one patchwork, X1."""
    import yaml
    from cobra_sim import worlds
    cfg = worlds.world_config()
    cfg["adaptation_terrains"] = {"X1": {"description": "T1 and T6, 2 m patches, T3 descents", "patch": 2.0,
                                         "level": ["T1", "T6"], "descent": ["T3"], "descent_fraction": 0.5,
                                         "goal": "downhill"}}
    (tmp_path / "draft.yaml").write_text(yaml.safe_dump(cfg))
    monkeypatch.setenv(worlds.WORLDS_ENV, str(tmp_path / "draft.yaml"))
    worlds._config_text.cache_clear()
    worlds._checked_config.cache_clear()
    yield
    monkeypatch.delenv(worlds.WORLDS_ENV)
    worlds._config_text.cache_clear()
    worlds._checked_config.cache_clear()


def test_a_collection_on_a_patchwork_labels_each_joint_with_its_ground(draft):
    from cobra_bringup.evaluation.touch_probe import collect
    from cobra_local_nav.library import NEXT_LIBRARY
    train = collect(["X1"], 24, (0, 9), 0, NEXT_LIBRARY, episode_time=3.0)
    val = collect(["X1"], 12, (100000, 100009), 1, NEXT_LIBRARY, episode_time=3.0)
    assert train["obs"].shape[0] == 24 and train["joint_kind"].shape == (24, 11)
    assert set(train["joint_kind"].ravel()) <= {"T1", "T6", "T3"} and len(set(train["episode"])) == 4
    again = collect(["X1"], 12, (100000, 100009), 1, NEXT_LIBRARY, episode_time=3.0)
    assert np.array_equal(again["obs"], val["obs"])                      # seeded
    oracle = collect(["X1"], 6, (100000, 100009), 1, NEXT_LIBRARY, episode_time=3.0, drive="oracle", noise=0.0)
    assert not np.array_equal(oracle["obs"][1:], val["obs"][1:6])         # other gaits, other touch
    with pytest.raises(ValueError, match="drive"):
        collect(["X1"], 6, (0, 9), 1, NEXT_LIBRARY, drive="scripted")
    from cobra_local_nav.networks import joint_taxels
    from cobra_sim.env import CobraTerrainEnv
    sim = CobraTerrainEnv(terrain="T1").sim
    out = probe(train, val, joint_taxels(sim.layout.link, sim.n_joints), 10, sim.layout.n_taxels, epochs=1)
    for name in ("joint_skin", "whole_skin", "state"):
        for target in ("kind", "descent"):
            s = out[name][target]
            assert 0 <= s["accuracy"] <= 1 and 0 <= s["majority"] <= 1 and set(s["per_terrain"]) == {"X1"}
    assert out["joint_skin"]["kind"]["n"] == 12 * 11 and out["state"]["kind"]["n"] == 12
    assert set(out["joint_skin"]) == {"kind", "descent", "gait"} and "gait" not in out["state"]
    assert val["gait"].shape == (12, 11) and (val["gait"] >= 0).all() and (val["gait"] < len(NEXT_LIBRARY)).all()
    held = train["gait"][1:6]                                             # library drive: one gait, held 10 steps
    assert all(np.bincount(row).argmax() == np.bincount(held[0]).argmax() for row in held)
    assert 0.0 <= out["body_on_two_kinds"] <= 1.0
