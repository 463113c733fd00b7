import math

import numpy as np
import pytest
import torch
from torch.distributions import Normal, TransformedDistribution
from torch.distributions.transforms import TanhTransform

from cobra_local_nav.learning.replay import ReplayBuffer
from cobra_local_nav.learning.sac import SAC, SACConfig
from cobra_local_nav.networks import SquashedGaussianActor, scale_action


def test_squashed_log_prob_matches_torch_distributions():
    torch.manual_seed(0)
    actor = SquashedGaussianActor(3, 2, (16, 16))
    obs = torch.randn(64, 3)
    a, logp = actor(obs)
    h = actor.body(obs)
    mu, std = actor.mu(h), torch.clamp(actor.log_std(h), -5, 2).exp()
    ref = TransformedDistribution(Normal(mu, std), [TanhTransform(cache_size=1)])
    expect = ref.log_prob(a.clamp(-1 + 1e-6, 1 - 1e-6)).sum(-1)
    assert torch.allclose(logp, expect, atol=2e-3)
    assert (a.abs() <= 1).all()


def test_sac_solves_a_one_step_bandit():
    """r = -(a - 0.5)^2 with done = 1: the deterministic action must move to 0.5."""
    sac = SAC(1, 1, SACConfig(hidden=(32, 32), batch_size=128, lr=3e-3, init_alpha=0.05), seed=0)
    buf = ReplayBuffer(1, 1, 5000, seed=0)
    rng = np.random.default_rng(0)
    a = rng.uniform(-1, 1, (2000, 1)).astype(np.float32)
    buf.add_batch({"obs": np.zeros((2000, 1)), "act": a, "rew": -((a[:, 0] - 0.5) ** 2),
                   "next_obs": np.zeros((2000, 1)), "done": np.ones(2000)})
    for _ in range(600):
        sac.update(buf.sample(128))
    with torch.no_grad():
        best, _ = sac.actor(torch.zeros(1, 1), deterministic=True)
    assert abs(float(best) - 0.5) < 0.15


def test_temperature_falls_when_entropy_is_above_target():
    sac = SAC(2, 2, SACConfig(hidden=(16, 16), batch_size=32, target_entropy=-20.0), seed=1)
    buf = ReplayBuffer(2, 2, 100)
    buf.add_batch({k: np.zeros((100, 2)) if k in ("obs", "act", "next_obs") else np.zeros(100)
                   for k in ReplayBuffer.FIELDS})
    before = sac.alpha
    for _ in range(50):
        stats = sac.update(buf.sample(32))
    assert sac.alpha < before and math.isfinite(stats["critic_loss"])


def test_state_dict_round_trip_continues_identically():
    cfg = SACConfig(hidden=(8, 8), batch_size=16)
    a, b = SAC(3, 2, cfg, seed=2), SAC(3, 2, cfg, seed=3)
    buf = ReplayBuffer(3, 2, 64, seed=0)
    rng = np.random.default_rng(1)
    buf.add_batch({"obs": rng.normal(size=(64, 3)), "act": rng.uniform(-1, 1, (64, 2)), "rew": rng.normal(size=64),
                   "next_obs": rng.normal(size=(64, 3)), "done": np.zeros(64)})
    a.update(buf.sample(16))
    b.load_state_dict(a.state_dict())

    def same(x, y):                          # every network, target, optimizer moment and the temperature
        nets = all(torch.equal(p, q) for m in ("actor", "critic", "critic_target")
                   for p, q in zip(getattr(x, m).state_dict().values(), getattr(y, m).state_dict().values()))
        moments = all(torch.equal(sx[k], sy[k]) for opt in ("actor_opt", "critic_opt", "alpha_opt")
                      for sx, sy in zip(getattr(x, opt).state_dict()["state"].values(),
                                        getattr(y, opt).state_dict()["state"].values())
                      for k in ("exp_avg", "exp_avg_sq", "step"))
        return nets and moments and torch.equal(x.log_alpha, y.log_alpha) and x.updates == y.updates

    assert same(a, b) and b.updates == 1
    batch = buf.sample(16)
    torch.manual_seed(5)
    sa = a.update(batch)
    torch.manual_seed(5)
    sb = b.update(batch)
    assert sa == pytest.approx(sb, rel=1e-3) and b.updates == a.updates == 2
    # and the step after it is the same step, up to BLAS rounding (whose kernels depend on where
    # the tensors lie in memory; Adam's first steps, about lr a weight, magnify it)
    assert all(torch.allclose(p, q, atol=1e-3) for p, q in zip(a.actor.parameters(), b.actor.parameters()))


def test_replay_ring_and_state():
    buf = ReplayBuffer(1, 1, 4, seed=0)
    for i in range(6):
        buf.add_batch({"obs": [[i]], "act": [[i]], "rew": [i], "next_obs": [[i]], "done": [0]})
    assert buf.size == 4 and buf.added == 6 and sorted(buf.data["rew"].tolist()) == [2, 3, 4, 5]
    again = ReplayBuffer.from_state(buf.state())
    assert np.array_equal(again.data["rew"], buf.data["rew"]) and again.pos == buf.pos
    assert np.array_equal(again.sample(8)["rew"].numpy(), buf.sample(8)["rew"].numpy())


def test_scale_action_maps_the_box():
    low, high = np.array([0.0, -5.0]), np.array([1.5, 5.0])
    assert np.allclose(scale_action([-1, 1], low, high), [0.0, 5.0])
    assert np.allclose(scale_action([0, 0], low, high), [0.75, 0.0])


@pytest.mark.parametrize("bc_loss", ["log_prob", "mse"])
def test_cloning_fits_the_teacher_and_the_q_filter_gates_it(bc_loss):
    """clone_update moves the mean and the spread onto the teacher's actions; in an
    update with a demo batch, the cloning term acts only where the critics rate the teacher higher."""
    rng = np.random.default_rng(0)
    obs = rng.normal(size=(512, 2)).astype(np.float32)
    teacher = np.tanh(obs[:, :1] * 2).astype(np.float32)               # a = tanh(2 s_0)
    demo = {"obs": torch.from_numpy(obs), "act": torch.from_numpy(teacher + rng.normal(0, 0.05, teacher.shape).astype(np.float32))}
    sac = SAC(2, 1, SACConfig(hidden=(32, 32), lr=3e-3, bc_loss=bc_loss), seed=0)

    def spread():                                                       # of the sampled actions
        with torch.no_grad():
            mean, _ = sac.actor(demo["obs"], deterministic=True)
            return mean, float(torch.stack([sac.actor(demo["obs"])[0] - mean for _ in range(20)]).std())
    _, spread0 = spread()
    for _ in range(400):
        idx = rng.integers(0, 512, 128)
        sac.clone_update({k: v[idx] for k, v in demo.items()})
    mean, spread1 = spread()
    assert float((mean - torch.from_numpy(teacher)).abs().mean()) < 0.1
    assert spread1 < 0.5 * spread0                  # toward the teacher's noise, from the initial std ~1
    batch = {"obs": demo["obs"][:64], "act": demo["act"][:64], "rew": torch.zeros(64),
             "next_obs": demo["obs"][:64], "done": torch.ones(64)}
    stats = sac.update(batch, demo={k: v[:64] for k, v in demo.items()}, bc_weight=1.0)
    assert 0.0 <= stats["bc_frac"] <= 1.0
    assert sac.update(batch, demo={k: v[:64] for k, v in demo.items()}, bc_weight=1.0, bc_filter=False)["bc_frac"] == 1.0


def test_residual_options_start_at_the_base_and_normalise_the_critics():
    """zero_mean_init: the deterministic action is 0 for any state (the residual's base);
    init_log_std sets the first spread; layer_norm puts LayerNorm in both critics."""
    import torch
    from cobra_local_nav.learning.sac import SAC, SACConfig
    sac = SAC(23, 7, SACConfig(hidden=(16, 16), zero_mean_init=True, init_log_std=-1.0, layer_norm=True))
    obs = torch.randn(5, 23)
    a, _ = sac.actor(obs, deterministic=True)
    assert torch.equal(a, torch.zeros(5, 7))
    h = sac.actor.body(obs)
    assert torch.allclose(sac.actor.log_std(h), torch.full((5, 7), -1.0))
    assert sum(isinstance(m, torch.nn.LayerNorm) for m in sac.critic.modules()) == 4


def test_colored_noise_is_unit_and_correlated_in_time():
    from cobra_local_nav.learning.sac import colored_noise
    rng = np.random.default_rng(0)
    lag1 = {}
    for beta in (0.0, 1.0, 2.0):
        x = colored_noise(beta, 256, 400, rng)
        assert x.shape == (256, 400)
        assert np.allclose(x.mean(0), 0, atol=1e-9) and np.allclose(x.std(0), 1.0)
        lag1[beta] = float(np.mean(x[1:] * x[:-1]))
    assert abs(lag1[0.0]) < 0.05 < lag1[1.0] < lag1[2.0]


@pytest.mark.parametrize("layer_norm,autotune,regularized", [(False, True, False), (True, True, False),
                                                             (False, False, False), (True, True, True)])
def test_the_update_is_the_textbook_step(layer_norm, autotune, regularized):
    """SAC.update (fused Adam, critics held in the actor loss, one backward for actor and
    temperature, the regularizers' deterministic action from the sampling pass, foreach
    Polyak) takes the step of the plain formulation: module calls, autograd, a stock
    torch.optim.Adam, eqs. 3, 5, 7 and 18 and the prior and smoothness terms as the
    docstring writes them."""
    import copy
    rng = np.random.default_rng(0)
    buf = ReplayBuffer(5, 3, 256, seed=0)
    buf.add_batch({"obs": rng.normal(size=(256, 5)), "act": rng.uniform(-1, 1, (256, 3)), "rew": rng.normal(size=256),
                   "next_obs": rng.normal(size=(256, 5)), "done": (rng.random(256) < 0.2).astype(np.float32)})
    cfg = SACConfig(hidden=(16, 16), autotune=autotune, lr=1e-3, layer_norm=layer_norm,
                    prior_weight=2.0 if regularized else 0.0, smooth_weight=1.0 if regularized else 0.0)
    sac = SAC(5, 3, cfg, seed=4)
    actor, critic, target = (copy.deepcopy(m) for m in (sac.actor, sac.critic, sac.critic_target))
    log_alpha = sac.log_alpha.detach().clone().requires_grad_(True)
    opts = [torch.optim.Adam(m.parameters(), lr=1e-3) for m in (actor, critic)] + [torch.optim.Adam([log_alpha], lr=1e-3)]
    for i in range(5):
        batch = buf.sample(32)
        torch.manual_seed(i)
        sac.update(batch)
        torch.manual_seed(i)
        alpha = log_alpha.detach().exp()
        with torch.no_grad():
            a2, logp2 = actor(batch["next_obs"])
            y = batch["rew"] + cfg.gamma * (1 - batch["done"]) * (torch.min(*target(batch["next_obs"], a2)) - alpha * logp2)
        q1, q2 = critic(batch["obs"], batch["act"])
        opts[1].zero_grad()
        (0.5 * (((q1 - y) ** 2).mean() + ((q2 - y) ** 2).mean())).backward()
        opts[1].step()
        a, logp = actor(batch["obs"])
        opts[0].zero_grad()
        actor_loss = (alpha * logp - torch.min(*critic(batch["obs"], a))).mean()
        if regularized:
            a_now, _ = actor(batch["obs"], deterministic=True)
            a_next, _ = actor(batch["next_obs"], deterministic=True)
            actor_loss = actor_loss + cfg.smooth_weight * (a_now - a_next).pow(2).sum(-1).mean() \
                + cfg.prior_weight * a_now.pow(2).sum(-1).mean()
        actor_loss.backward()
        opts[0].step()
        if autotune:
            opts[2].zero_grad()
            (-(log_alpha * (logp.detach() + sac.target_entropy)).mean()).backward()
            opts[2].step()
        with torch.no_grad():
            for pt, pc in zip(target.parameters(), critic.parameters()):
                pt.mul_(1 - cfg.tau).add_(cfg.tau * pc)
    for mine, theirs in ((sac.actor, actor), (sac.critic, critic), (sac.critic_target, target)):
        for (k, p), q in zip(mine.named_parameters(), theirs.parameters()):
            assert torch.allclose(p, q, rtol=1e-4, atol=1e-6), k
    assert torch.allclose(sac.log_alpha, log_alpha)


def test_state_dict_keeps_the_checkpoint_layout():
    """Checkpoints keep their keys and shapes (q1.*/q2.* critics, actor body/mu/log_std) and
    the optimizers' state reads as a plain torch.optim.Adam's, so runs resume across versions."""
    sac = SAC(4, 2, SACConfig(hidden=(8, 8)))
    buf = ReplayBuffer(4, 2, 64, seed=0)
    rng = np.random.default_rng(0)
    buf.add_batch({"obs": rng.normal(size=(64, 4)), "act": rng.uniform(-1, 1, (64, 2)), "rew": rng.normal(size=64),
                   "next_obs": rng.normal(size=(64, 4)), "done": np.zeros(64)})
    sac.update(buf.sample(16))
    state = sac.state_dict()
    assert set(state) == {"actor", "critic", "critic_target", "log_alpha", "actor_opt", "critic_opt", "alpha_opt",
                          "updates", "target_entropy"}
    assert {k: tuple(v.shape) for k, v in state["actor"].items()} == {
        "body.0.weight": (8, 4), "body.0.bias": (8,), "body.2.weight": (8, 8), "body.2.bias": (8,),
        "mu.weight": (2, 8), "mu.bias": (2,), "log_std.weight": (2, 8), "log_std.bias": (2,)}
    q = {"0.weight": (8, 6), "0.bias": (8,), "2.weight": (8, 8), "2.bias": (8,), "4.weight": (1, 8), "4.bias": (1,)}
    for key in ("critic", "critic_target"):
        assert {k: tuple(v.shape) for k, v in state[key].items()} == {f"q{i}.{k}": s for i in (1, 2) for k, s in q.items()}
    assert state["log_alpha"].shape == () and state["updates"] == 1
    for key, params in (("actor_opt", sac.actor.parameters()), ("critic_opt", sac.critic.parameters()),
                        ("alpha_opt", [sac.log_alpha])):
        params = list(params)
        plain = torch.optim.Adam([torch.zeros_like(p, requires_grad=True) for p in params], lr=sac.config.lr).state_dict()
        assert state[key]["param_groups"] == plain["param_groups"]
        assert sorted(state[key]["state"]) == list(range(len(params)))
        for i, p in enumerate(params):
            s = state[key]["state"][i]
            assert set(s) == {"step", "exp_avg", "exp_avg_sq"} and s["step"].shape == ()
            assert s["exp_avg"].shape == s["exp_avg_sq"].shape == p.shape
    again = SAC(4, 2, SACConfig(hidden=(8, 8)), seed=5)
    again.load_state_dict(state)
    assert all(g["fused"] for opt in (again.actor_opt, again.critic_opt, again.alpha_opt) for g in opt.param_groups)


def test_the_smoothness_term_holds_the_action_across_consecutive_states():
    """A bandit whose best action flips sign with the state (r = a * s, s = +-1, next state -s):
    without CAPS' term the actor follows the sign, with a heavy one it barely moves between the
    two states (Mysore et al. 2021, eq. 4)."""
    def spread(weight):
        sac = SAC(1, 1, SACConfig(hidden=(32, 32), batch_size=128, lr=3e-3, init_alpha=0.01, smooth_weight=weight),
                  seed=0)
        rng = np.random.default_rng(0)
        s = rng.choice([-1.0, 1.0], (2000, 1)).astype(np.float32)
        a = rng.uniform(-1, 1, (2000, 1)).astype(np.float32)
        buf = ReplayBuffer(1, 1, 5000, seed=0)
        buf.add_batch({"obs": s, "act": a, "rew": a[:, 0] * s[:, 0], "next_obs": -s, "done": np.ones(2000)})
        for _ in range(400):
            sac.update(buf.sample(128))
        with torch.no_grad():
            act, _ = sac.actor(torch.tensor([[1.0], [-1.0]]), deterministic=True)
        return float(act[0] - act[1])
    assert spread(0.0) > 1.0 and abs(spread(50.0)) < 0.3


def prior_bandit(weight: float, slope: float, start: float | None = None) -> np.ndarray:
    """The deterministic action at s = -0.5 and 0.5 after 600 updates on a bandit whose return
    is ``slope`` x a, with the prior term of ``weight``; ``start``: the actor's first action
    everywhere, anchored there by set_prior (else the residual's 0)."""
    sac = SAC(1, 1, SACConfig(hidden=(32, 32), batch_size=128, lr=3e-3, init_alpha=0.01, prior_weight=weight,
                              zero_mean_init=True), seed=0)
    if start is not None:
        with torch.no_grad():
            sac.actor.mu.bias.fill_(float(np.arctanh(start)))
        sac.set_prior(sac.actor)
    rng = np.random.default_rng(0)
    s = rng.uniform(-1, 1, (2000, 1)).astype(np.float32)
    a = rng.uniform(-1, 1, (2000, 1)).astype(np.float32)
    buf = ReplayBuffer(1, 1, 5000, seed=0)
    buf.add_batch({"obs": s, "act": a, "rew": slope * a[:, 0], "next_obs": s, "done": np.ones(2000)})
    for _ in range(600):
        sac.update(buf.sample(128))
    with torch.no_grad():
        act, _ = sac.actor(torch.tensor([[-0.5], [0.5]]), deterministic=True)
    return act[:, 0].numpy()


def test_the_prior_term_holds_a_residual_near_its_base():
    """A bandit whose return grows a little with the action (r = 0.1 a): without the prior the
    deterministic action goes to the edge; with prior_weight 1 it stays where the pull and
    the critic's slope balance, about 0.1 / (2 x 1) = 0.05 from the base (action 0)."""
    free, held = prior_bandit(0.0, 0.1), prior_bandit(1.0, 0.1)
    assert free.min() > 0.8 and np.all(np.abs(held) < 0.15), (free, held)


def test_the_prior_term_holds_a_fine_tune_near_the_gait_it_started_from():
    """set_prior anchors the term at a trained actor's action (here 0.5 everywhere) instead of
    0: against a critic's slope toward -1 (r = -0.1 a) the fine-tune stays about 0.05 below
    its start with the anchor, and runs to the edge without the term."""
    free, held = prior_bandit(0.0, -0.1, start=0.5), prior_bandit(1.0, -0.1, start=0.5)
    assert free.max() < -0.8 and np.all(np.abs(held - 0.5) < 0.15), (free, held)
