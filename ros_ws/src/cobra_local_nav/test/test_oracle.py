"""The per-patch oracle (cobra_local_nav.learning.oracle): on a patchwork, the library gait of
the curriculum terrain under the body (whole) or under each joint."""

import numpy as np
import pytest
import yaml

from cobra_local_nav.learning.oracle import OneGait, PatchOracle, kind_at_com, kind_index, kinds_at_joints


class Gait:
    def __init__(self, terrain):
        self.manifest = {"terrains": [terrain]}


@pytest.fixture
def patchwork_env(tmp_path, monkeypatch):
    from cobra_sim import worlds
    from cobra_sim.env import CobraTerrainEnv
    cfg = worlds.world_config()
    cfg["adaptation_terrains"] = {"X1": {"description": "T1 and T6, 2 m patches", "patch": 2.0, "level": ["T1", "T6"]}}
    (tmp_path / "draft.yaml").write_text(yaml.safe_dump(cfg))
    monkeypatch.setenv(worlds.WORLDS_ENV, str(tmp_path / "draft.yaml"))
    worlds._config_text.cache_clear()
    worlds._checked_config.cache_clear()
    env = CobraTerrainEnv(terrain="X1", terrain_seed=2, episode_time=1.0)
    env.reset(seed=0)
    yield env
    monkeypatch.delenv(worlds.WORLDS_ENV)
    worlds._config_text.cache_clear()
    worlds._checked_config.cache_clear()


def test_the_oracle_picks_the_gait_of_the_patch_under_the_body_or_each_joint(patchwork_env):
    env = patchwork_env
    library = [Gait("T6"), Gait("T1"), Gait("T1")]
    assert kind_index(library) == {"T6": 0, "T1": 1}           # the first gait trained there
    patches = env.world.patches
    x, y, _, _ = env.sim.robot_frame()
    whole = PatchOracle(library, "whole")(env, None)
    assert (whole == {"T6": 0, "T1": 1}[patches.kind_at(x, y)]).all() and whole.shape == (11,)
    links = env.sim.data.xipos[env.sim.info.link_body_ids, :2]
    joints = (links[:-1] + links[1:]) / 2
    per = PatchOracle(library, "joint")(env, None)
    assert per.tolist() == [{"T6": 0, "T1": 1}[patches.kind_at(px, py)] for px, py in joints]
    assert (OneGait(2)(env, None) == 2).all()
    with pytest.raises(ValueError, match="no library gait was trained on"):
        PatchOracle([Gait("T1")], "whole").gait_of("T6")
    assert kinds_at_joints(env) == [patches.kind_at(px, py) for px, py in joints]
    assert kind_at_com(env) == patches.kind_at(x, y)
    with pytest.raises(ValueError, match="per"):
        PatchOracle(library, "link")


def test_body_tilt_is_the_slope_of_the_plane_through_the_links():
    from cobra_local_nav.learning.oracle import body_tilt
    x, y = np.meshgrid(np.linspace(0, 1.6, 4), np.linspace(-0.2, 0.2, 3))
    for deg, axis in ((0.0, 0), (20.0, 0), (35.0, 1)):
        z = np.tan(np.radians(deg)) * (x if axis == 0 else y)
        assert body_tilt(np.c_[x.ravel(), y.ravel(), z.ravel() + 0.3]) == pytest.approx(deg, abs=1e-9)


class TiltedBody:
    """An env whose links lie on a plane tilted by ``deg`` degrees (sim.link_positions)."""

    def __init__(self):
        self.deg = 0.0
        self.unwrapped = self
        self.sim = self
        self.n_joints = 11

    def link_positions(self):
        x = np.linspace(0.0, 1.7, 12)
        return np.c_[x, 0.1 * np.sin(x), np.tan(np.radians(self.deg)) * x]


def test_the_tilt_switch_follows_the_smoothed_tilt_and_forgets_it_on_reset():
    from cobra_local_nav.learning.oracle import TiltSwitch
    env, switch = TiltedBody(), TiltSwitch(tilted=4, level=5, threshold_deg=15.0, smoothing=0.5)
    assert (switch(env, None) == 5).all() and switch(env, None).shape == (11,)
    env.deg = 20.0                                    # smoothed: 10 degrees, then 15, then 17.5
    assert switch(env, None)[0] == 5 and switch(env, None)[0] == 5 and switch(env, None)[0] == 4
    env.deg = 0.0
    assert switch(env, None)[0] == 5                  # 8.75
    env.deg = 20.0
    switch.reset()
    assert (switch(env, None) == 4).all()             # no memory of the level ground
    with pytest.raises(ValueError, match="threshold_deg"):
        TiltSwitch(0, 1, threshold_deg=95.0)


def test_the_switch_with_hysteresis_turns_past_the_threshold_plus_h_and_back_below_it_minus_h():
    from cobra_local_nav.learning.oracle import TiltSwitch
    env, switch = TiltedBody(), TiltSwitch(tilted=4, level=5, threshold_deg=15.0, smoothing=0.0, hysteresis_deg=3.0)
    seen = []
    for deg in (10.0, 16.0, 17.0, 18.5, 16.0, 12.5, 11.5, 16.0):       # unsmoothed: the tilt as it is
        env.deg = deg
        seen.append(int(switch(env, None)[0]))
    assert seen == [5, 5, 5, 4, 4, 4, 5, 5]
    switch.reset()
    env.deg = 16.0
    assert switch(env, None)[0] == 4                  # the first step: the threshold alone
    with pytest.raises(ValueError, match="hysteresis_deg"):
        TiltSwitch(0, 1, threshold_deg=10.0, hysteresis_deg=10.0)


def test_flip_errors_flip_joints_alone_or_the_whole_body_at_the_rate_and_repeat_per_episode():
    from cobra_local_nav.learning.oracle import FlipErrors

    def level(env, obs):
        return np.full(11, 5, np.int64)

    def run(policy, steps=400):
        policy.reset()
        return np.array([policy(None, None) for _ in range(steps)])

    scattered, whole = FlipErrors(level, 4, 5, 0.1, "joint"), FlipErrors(level, 4, 5, 0.1, "body")
    a, b = run(scattered), run(whole)
    assert set(np.unique(a)) == {4, 5} and abs((a == 4).mean() - 0.1) < 0.02
    assert all(len(set(row)) == 1 for row in b) and abs((b[:, 0] == 4).mean() - 0.1) < 0.04
    assert 0 < ((a == 4).sum(1) > 0).mean() and any(0 < (row == 4).sum() < 11 for row in a)
    again = FlipErrors(level, 4, 5, 0.1, "joint")
    assert (run(again) == a).all()                         # the same episode's draws, in a fresh run
    assert not (run(again) == a).all()                     # the next episode draws anew
    assert (run(FlipErrors(level, 4, 5, 0.0, "joint")) == 5).all()
    with pytest.raises(ValueError, match="flip errors"):
        FlipErrors(level, 4, 5, 1.5)


def test_the_switch_with_a_dwell_turns_a_joint_only_after_n_calls_in_a_row():
    from cobra_local_nav.learning.oracle import TiltSwitch
    env, switch = TiltedBody(), TiltSwitch(tilted=4, level=5, threshold_deg=15.0, smoothing=0.0, dwell_steps=3)
    seen = []
    for deg in (10.0, 16.0, 16.0, 10.0, 16.0, 16.0, 16.0, 16.0, 10.0, 10.0, 10.0):
        env.deg = deg
        seen.append(int(switch(env, None)[0]))
    assert seen == [5, 5, 5, 5, 5, 5, 4, 4, 4, 4, 5]      # a call that flips back restarts the count
    switch.reset()
    env.deg = 16.0
    assert switch(env, None)[0] == 4                      # the first step: the call itself
    with pytest.raises(ValueError, match="dwell_steps"):
        TiltSwitch(0, 1, dwell_steps=0)


def test_the_switch_with_consensus_leans_each_threshold_toward_the_bodys_last_choice():
    from cobra_local_nav.learning.oracle import TiltSwitch
    env = TiltedBody()
    plain, leaning = (TiltSwitch(tilted=4, level=5, threshold_deg=15.0, smoothing=0.0, consensus_deg=c)
                      for c in (0.0, 5.0))
    seen = []
    for deg in (18.0, 22.0, 12.0, 9.0, 18.0):
        env.deg = deg
        seen.append((int(plain(env, None)[0]), int(leaning(env, None)[0])))
    # the first step: 15 degrees for both; then the whole body rolling lowers it to 10, and
    # the whole body sidewinding raises it to 20
    assert seen == [(4, 4), (4, 4), (5, 4), (5, 5), (4, 5)]
    with pytest.raises(ValueError, match="consensus_deg"):
        TiltSwitch(0, 1, threshold_deg=10.0, consensus_deg=10.0)


def test_the_majority_vote_puts_every_joint_on_the_gait_most_joints_chose():
    from cobra_local_nav.learning.oracle import MajorityVote

    class Calls:
        def __init__(self):
            self.resets = 0

        def reset(self):
            self.resets += 1

        def __call__(self, env, obs):
            return self.calls

    inner = Calls()
    vote = MajorityVote(inner)
    for calls, want in (([4, 5, 5, 4, 5], 5), ([4, 4, 5], 4), ([5, 4, 4, 5], 5), ([2, 2, 2], 2)):
        inner.calls = np.array(calls)
        got = vote(None, None)
        assert got.tolist() == [want] * len(calls)           # a tie goes to the first joint's gait
    vote.reset()
    assert inner.resets == 1


def test_the_switch_with_a_rough_gait_takes_it_on_a_tilt_that_swings_and_not_on_the_level():
    from cobra_local_nav.learning.oracle import TiltSwitch, tilt_switch
    env = TiltedBody()
    switch = TiltSwitch(tilted=4, level=5, threshold_deg=15.0, smoothing=0.0, rough=3, roughness_deg=5.0,
                        roughness_smoothing=0.0)                  # roughness: |tilt - last tilt| as it is
    seen = []
    for deg in (20.0, 20.0, 30.0, 20.0, 20.0, 0.0, 20.0):
        env.deg = deg
        seen.append(int(switch(env, None)[0]))
    # steady at 20: tilted; a swing of 10 degrees: rough while it lasts; level ground stays level
    # whatever its swing (20 to 0); back at 20 after a swing of 20: rough
    assert seen == [4, 4, 3, 3, 4, 5, 3]
    switch.reset()
    env.deg = 20.0
    assert switch(env, None)[0] == 4                  # no memory of the swings
    smoothed = TiltSwitch(tilted=4, level=5, threshold_deg=15.0, smoothing=0.0, rough=3, roughness_deg=5.0,
                          roughness_smoothing=0.5)
    seen = []
    for deg in (20.0, 30.0, 30.0, 30.0):              # roughness 0, 5, 2.5, 1.25: never past 5
        env.deg = deg
        seen.append(int(smoothed(env, None)[0]))
    assert seen == [4, 4, 4, 4]
    names = ["a", "b", "c", "d"]
    assert tilt_switch(names, "a", "b", rough="c", roughness_deg=2.0).rough == 2
    assert tilt_switch(names, "a", "b").rough is None
    with pytest.raises(ValueError, match="rough gait 'z'"):
        tilt_switch(names, "a", "b", rough="z", roughness_deg=2.0)
    for bad in ({"rough": 3}, {"roughness_deg": 2.0}, {"rough": 3, "roughness_deg": 2.0, "roughness_smoothing": 1.0}):
        with pytest.raises(ValueError, match="roughness"):
            TiltSwitch(0, 1, **bad)
