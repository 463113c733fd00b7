import math

import pytest
import torch
from torch import nn

from cobra_local_nav.learning.discrete_sac import DiscreteSAC, DiscreteSACConfig, JointActionQ

K, M = 2, 3


class Heads(nn.Module):
    def __init__(self, d_in):
        super().__init__()
        self.net = nn.Sequential(nn.Linear(d_in, 32), nn.ReLU(), nn.Linear(32, K * M))

    def forward(self, x):
        return self.net(x).view(-1, K, M)


def bandit_batch(n=256):
    """Context c in {0, 1, 2} one-hot; head 0 is rewarded for choosing c, head 1 for c + 1 mod 3."""
    c = torch.randint(0, 3, (n,))
    obs = nn.functional.one_hot(c, 3).float()
    act = torch.randint(0, M, (n, K))
    rew = (act[:, 0] == c).float() + (act[:, 1] == (c + 1) % 3).float()
    return {"obs_actor": obs, "obs_critic": obs, "act": act, "rew": rew, "next_obs_actor": obs,
            "next_obs_critic": obs, "done": torch.ones(n)}, obs, c


def trained_on_the_bandit(critic_factory, **config):
    """A DiscreteSAC after 400 updates on the bandit, and 60 fresh contexts with its choices."""
    torch.manual_seed(0)
    sac = DiscreteSAC(Heads(3), critic_factory, K, M, DiscreteSACConfig(lr=3e-3, init_alpha=0.05, **config))
    for _ in range(400):
        batch, _, _ = bandit_batch()
        sac.update(batch)
    _, obs, c = bandit_batch(60)
    choice = sac.act(obs, deterministic=True)
    assert (choice[:, 0] == c).float().mean() > 0.95
    assert (choice[:, 1] == (c + 1) % 3).float().mean() > 0.95
    return sac, obs, c


def test_factorized_heads_learn_a_contextual_bandit():
    trained_on_the_bandit(lambda: Heads(3))


@pytest.mark.parametrize("fraction,falls", [(0.1, True), (0.99, False)])
def test_temperature_tracks_the_entropy_target(fraction, falls):
    """A uniform policy has entropy log m: below a target near log m alpha must rise."""
    torch.manual_seed(1)
    actor = Heads(3)
    nn.init.zeros_(actor.net[-1].weight)
    nn.init.zeros_(actor.net[-1].bias)
    sac = DiscreteSAC(actor, lambda: Heads(3), K, M, DiscreteSACConfig(target_entropy_fraction=fraction, lr=1e-2))
    assert sac.target_entropy == pytest.approx(fraction * math.log(M))
    before = sac.alpha
    for _ in range(20):
        batch, _, _ = bandit_batch()
        batch["rew"] = torch.zeros_like(batch["rew"])           # nothing to learn: the policy stays ~uniform
        sac.update(batch)
    assert (sac.alpha < before) == falls


def test_fraction_out_of_range_is_refused():
    with pytest.raises(ValueError, match="target_entropy_fraction"):
        DiscreteSACConfig(target_entropy_fraction=1.0)


def test_critic_only_update_holds_the_actor_and_the_temperature():
    torch.manual_seed(2)
    sac = DiscreteSAC(Heads(3), lambda: Heads(3), K, M, DiscreteSACConfig(lr=1e-2))
    before = {k: v.clone() for k, v in sac.actor.state_dict().items()}
    alpha = sac.alpha
    for _ in range(5):
        stats = sac.update(bandit_batch()[0], actor=False)
    assert "actor_loss" not in stats and sac.alpha == alpha
    assert all(torch.equal(before[k], v) for k, v in sac.actor.state_dict().items())


class JointQ(JointActionQ):
    """An MLP over the context and the one-hot joint action."""
    K, m = K, M

    def __init__(self, d_in):
        super().__init__()
        self.net = nn.Sequential(nn.Linear(d_in + K * M, 64), nn.ReLU(), nn.Linear(64, 1))

    def q_of(self, obs, onehot):
        B, N = onehot.shape[:2]
        return self.net(torch.cat([obs[:, None].expand(B, N, -1), onehot.reshape(B, N, -1)], -1)).squeeze(-1)


@pytest.mark.parametrize("others", ["replay", "policy"])
def test_a_joint_action_critic_learns_the_contextual_bandit_too(others):
    sac, obs, c = trained_on_the_bandit(lambda: JointQ(3), critic="joint", others=others)
    # the critic learnt the joint action's value: 2 for both right, 0 for both wrong
    right = torch.stack([c, (c + 1) % 3], -1)
    q = sac.q1.values(obs, torch.stack([right, (right + 1) % 3], 1))
    assert (q[:, 0] - 2.0).abs().mean() < 0.3 and q[:, 1].abs().mean() < 0.3


def test_counterfactual_switches_one_head_and_keeps_the_others():
    torch.manual_seed(3)
    q = JointQ(3)
    obs = torch.randn(5, 3)
    act = torch.randint(0, M, (5, K))
    cf = q.counterfactual(obs, act)
    for j in range(K):
        for g in range(M):
            switched = act.clone()
            switched[:, j] = g
            assert torch.allclose(cf[:, j, g], q.values(obs, switched[:, None]).squeeze(1), atol=1e-6)


def test_the_critic_option_must_match_the_critic_module():
    with pytest.raises(ValueError, match="joint-action"):
        DiscreteSAC(Heads(3), lambda: Heads(3), K, M, DiscreteSACConfig(critic="joint"))
    with pytest.raises(ValueError, match="per-head"):
        DiscreteSAC(Heads(3), lambda: JointQ(3), K, M, DiscreteSACConfig())
    with pytest.raises(ValueError, match="critic must be"):
        DiscreteSACConfig(critic="both")
    with pytest.raises(ValueError, match="others"):
        DiscreteSACConfig(critic="joint", others="all")


def test_cloning_learns_the_teachers_choices_and_stays_in_the_actor_loss():
    """clone_update: cross-entropy on a teacher's choices (head 0 picks the context, head 1 the
    next one) makes the argmax the teacher's; update(demo=...) keeps the cloning in eq. 12 and
    holds the clone where the critics have nothing to say (zero reward)."""
    torch.manual_seed(3)
    sac = DiscreteSAC(Heads(3), lambda: Heads(3), K, M, DiscreteSACConfig(lr=3e-3))
    batch, obs, c = bandit_batch(512)
    teacher = torch.stack([c, (c + 1) % 3], -1)
    demo = {"obs": obs, "act": teacher}
    first = sac.clone_loss(obs, teacher).item()
    for _ in range(200):
        loss = sac.clone_update(demo)
    assert loss < 0.2 * first
    assert torch.equal(sac.act(obs, deterministic=True), teacher)
    batch["rew"] = torch.zeros_like(batch["rew"])
    for _ in range(50):
        sac.update(batch, demo=demo, bc_weight=1.0)
    assert torch.equal(sac.act(obs, deterministic=True), teacher)
