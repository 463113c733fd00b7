"""Soft Actor-Critic for discrete actions with factorized heads (the Adaptors' learner).

Christodoulou, "Soft Actor-Critic for Discrete Action Settings" (arXiv:1910.07207); its
equation numbers below. An action is one choice among m options for each of K heads (the
Adaptors: K = 11 joints, m = 6 gaits of the library). With a policy that outputs the full
distribution pi(.|s) per head, every expectation over actions is computed exactly:
- soft state value (eq. 3):  V(s') = sum_a pi(a|s') [min_i Q'_i(s', a) - alpha log pi(a|s')]
- critic target:             y = r + gamma (1 - done) V(s'), per head; J_Q = 1/2 (Q_i(s, a_t) - y)^2
- actor (eq. 12):            J_pi = sum_a pi(a|s) [alpha log pi(a|s) - min_i Q_i(s, a)]
- temperature (eq. 11):      J(alpha) = alpha (H(pi(.|s)) - H_target), through log alpha
Each head has its own Q_j(s, .), all computed from the same (centralized) critic input, and
the heads' losses are summed: the critic of a decentralized actor (decSAC: each head sees its
own local input) or of one centralized actor with factorized heads (SAC) alike.

``critic: joint`` (a JointActionQ, as adaptors.JointActionCritic) instead learns one Q(s, a_1..a_K) of the whole
joint action (a centralized critic as in MADDPG/COMA). Its expectations over 6^11 joint actions
are not exact: the target samples ``target_samples`` joint actions a' ~ pi(.|s'),
    y = r + gamma (1 - done) [mean_a' min_i Q'_i(s', a') + alpha sum_j H(pi_j(.|s'))],
and head j's actor loss takes the expectation over its own choice exactly, the other joints'
choices a_-j as replayed (``others: replay``, MADDPG's form) or drawn from the current policy
(``others: policy``, COMA's), eq. 12 per head:
    J_pi = sum_j sum_g pi_j(g|o_j) [alpha log pi_j(g|o_j) - min_i Q_i(s, a_-j, a_j = g)].

The cloned warm start (TrainConfig ``bc_updates``, ``bc_weight``): the actor learns a teacher's
choices on its warm-up data by cross-entropy, J_BC = -sum_j log pi_j(a_j^teacher | o_j), first
alone (``clone_update``), then as ``bc_weight`` x J_BC added to eq. 12 on a batch of that data
while the replay keeps it (``update(demo=...)``), as the continuous SAC does (sac.py).

``target_entropy_fraction`` sets H_target = fraction * log m per head. Near 1 (the maximum,
log m) the temperature grows without bound when few actions are good, as others have
reported; the fraction is a config value chosen by a measured sweep (README "Learning").
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
import torch.nn.functional as F
from torch import nn


class JointActionQ(nn.Module):
    """A critic of the whole joint action: subclasses give ``q_of(obs, onehot (B, N, K, m)) ->
    (B, N)`` and set ``K`` and ``m``; this adds the two queries DiscreteSAC makes of it."""

    K: int
    m: int

    def q_of(self, obs: torch.Tensor, onehot: torch.Tensor) -> torch.Tensor:
        raise NotImplementedError

    def values(self, obs: torch.Tensor, act: torch.Tensor) -> torch.Tensor:
        """(B, N): Q of the joint actions act (B, N, K) (option indices)."""
        return self.q_of(obs, F.one_hot(act.long(), self.m).float())

    def counterfactual(self, obs: torch.Tensor, act: torch.Tensor) -> torch.Tensor:
        """(B, K, m): Q(s, a with a_j = g) for each head j and option g, the others as in act (B, K)."""
        B, K, m = act.shape[0], self.K, self.m
        variants = F.one_hot(act.long(), m).float()[:, None, None].repeat(1, K, m, 1, 1)   # (B, K, m, K, m)
        jj = torch.arange(K)
        variants[:, jj, :, jj, :] = torch.eye(m)                                           # head j -> option g
        return self.q_of(obs, variants.view(B, K * m, K, m)).view(B, K, m)


@dataclass(frozen=True)
class DiscreteSACConfig:
    lr: float = 3e-4
    gamma: float = 0.99
    tau: float = 0.005
    batch_size: int = 256
    init_alpha: float = 0.2
    target_entropy_fraction: float = 0.5
    critic: str = "marginal"           # "marginal": Q_j(s, a_j) per head; "joint": Q(s, a_1..a_K)
    target_samples: int = 4            # joint critic: sampled a' ~ pi(.|s') per target
    others: str = "replay"             # joint critic: the other heads' choices in the actor loss

    def __post_init__(self):
        if not 0.0 < self.target_entropy_fraction < 1.0:
            raise ValueError(f"target_entropy_fraction must lie in (0, 1), got {self.target_entropy_fraction!r}")
        if (self.critic not in ("marginal", "joint") or self.target_samples < 1
                or self.others not in ("replay", "policy")):
            raise ValueError(f"critic must be 'marginal' or 'joint', target_samples >= 1 and others 'replay' "
                             f"or 'policy', got {self.critic!r}, {self.target_samples!r}, {self.others!r}")


class DiscreteSAC:
    """``actor(obs_actor) -> (B, K, m) logits``; ``critic_factory() -> module(obs_critic) ->
    (B, K, m)`` Q-values (called three times: twin critics and a target copy of each)."""

    def __init__(self, actor: nn.Module, critic_factory, n_heads: int, n_actions: int,
                 config: DiscreteSACConfig = DiscreteSACConfig()):
        self.config, self.K, self.m = config, n_heads, n_actions
        self.actor = actor
        self.q1, self.q2 = critic_factory(), critic_factory()
        self.joint = config.critic == "joint"
        if self.joint != isinstance(self.q1, JointActionQ):
            raise ValueError(f"critic {config.critic!r} needs a {'joint-action' if self.joint else 'per-head'} "
                             f"critic module, got {type(self.q1).__name__}")
        self.q1_t, self.q2_t = critic_factory(), critic_factory()
        self.q1_t.load_state_dict(self.q1.state_dict())
        self.q2_t.load_state_dict(self.q2.state_dict())
        for p in list(self.q1_t.parameters()) + list(self.q2_t.parameters()):
            p.requires_grad_(False)
        self.target_entropy = config.target_entropy_fraction * math.log(n_actions)
        self.log_alpha = torch.tensor(math.log(config.init_alpha), requires_grad=True)
        self.actor_opt = torch.optim.Adam(self.actor.parameters(), lr=config.lr)
        self.critic_opt = torch.optim.Adam(list(self.q1.parameters()) + list(self.q2.parameters()), lr=config.lr)
        self.alpha_opt = torch.optim.Adam([self.log_alpha], lr=config.lr)
        self.updates = 0

    @property
    def alpha(self) -> float:
        return float(self.log_alpha.detach().exp())

    def policy(self, obs_actor):
        logits = self.actor(obs_actor)
        return F.softmax(logits, -1), F.log_softmax(logits, -1)        # (B, K, m) each

    def act(self, obs_actor, deterministic: bool = False) -> torch.Tensor:
        """(B, K) chosen options: one-hot choices, sampled (or the most likely)."""
        with torch.no_grad():
            probs, _ = self.policy(obs_actor)
            return probs.argmax(-1) if deterministic else torch.distributions.Categorical(probs=probs).sample()

    def clone_loss(self, obs_actor, act) -> torch.Tensor:
        """J_BC: the mean over the batch of -sum_j log pi_j(a_j | o_j), the teacher's choices ``act`` (B, K)."""
        _, logp = self.policy(obs_actor)
        return -logp.gather(-1, act.long()[..., None]).squeeze(-1).sum(-1).mean()

    def clone_update(self, batch: dict) -> float:
        """One behaviour-cloning step on the batch's choices (the warm start from a teacher's data)."""
        loss = self.clone_loss(batch["obs"], batch["act"])
        self.actor_opt.zero_grad()
        loss.backward()
        self.actor_opt.step()
        return loss.item()

    def update(self, batch: dict, actor: bool = True, demo: dict | None = None, bc_weight: float = 0.0) -> dict:
        """batch: obs_actor, obs_critic, act (B, K) long, rew (B,), next_obs_actor,
        next_obs_critic, done (B,). Without the _actor/_critic keys, obs and next_obs serve
        both (the actor module then picks its own part, as the Adaptors do). ``actor=False``
        updates the critics only (the warm start: they learn the warm-up data's values first).
        With a ``demo`` batch (the teacher's warm-up data), the actor loss adds ``bc_weight`` x J_BC."""
        if "obs_actor" not in batch:
            batch = {**batch, "obs_actor": batch["obs"], "obs_critic": batch["obs"],
                     "next_obs_actor": batch["next_obs"], "next_obs_critic": batch["next_obs"]}
        a, r, done = batch["act"].long(), batch["rew"], batch["done"]
        alpha = self.log_alpha.exp().detach()
        s, s2 = batch["obs_critic"], batch["next_obs_critic"]
        with torch.no_grad():                                              # eq. 3
            p2, logp2 = self.policy(batch["next_obs_actor"])
            if self.joint:                                                 # sampled joint actions
                a2 = torch.distributions.Categorical(probs=p2).sample((self.config.target_samples,)).transpose(0, 1)
                q_next = torch.min(self.q1_t.values(s2, a2), self.q2_t.values(s2, a2)).mean(1)
                v_next = q_next - alpha * (p2 * logp2).sum(-1).sum(-1)     # (B,)
                y = r + self.config.gamma * (1.0 - done) * v_next
            else:
                q_next = torch.min(self.q1_t(s2), self.q2_t(s2))
                v_next = (p2 * (q_next - alpha * logp2)).sum(-1)           # (B, K)
                y = r[:, None] + self.config.gamma * (1.0 - done[:, None]) * v_next
        if self.joint:
            q1, q2 = self.q1.values(s, a[:, None]).squeeze(1), self.q2.values(s, a[:, None]).squeeze(1)
            critic_loss = 0.5 * (F.mse_loss(q1, y) + F.mse_loss(q2, y))
        else:
            q1 = self.q1(s).gather(-1, a[..., None]).squeeze(-1)
            q2 = self.q2(s).gather(-1, a[..., None]).squeeze(-1)
            critic_loss = 0.5 * (F.mse_loss(q1, y) + F.mse_loss(q2, y)) * self.K
        self.critic_opt.zero_grad()
        critic_loss.backward()
        self.critic_opt.step()
        stats = {"critic_loss": critic_loss.item()}
        if actor:
            bc = None if demo is None or bc_weight <= 0 else (demo["obs"], demo["act"], bc_weight)
            stats.update(self._actor_update(batch["obs_actor"], s, a, alpha, bc))
        with torch.no_grad():
            for net, tgt in ((self.q1, self.q1_t), (self.q2, self.q2_t)):
                for p, pt in zip(net.parameters(), tgt.parameters()):
                    pt.mul_(1.0 - self.config.tau).add_(self.config.tau * p)
        self.updates += 1
        return {**stats, "alpha": self.alpha}

    def _actor_update(self, obs_actor, obs_critic, act, alpha, bc=None) -> dict:
        probs, logp = self.policy(obs_actor)                               # eq. 12
        with torch.no_grad():                                              # (B, K, m) either way
            if self.joint:
                if self.config.others == "policy":
                    act = torch.distributions.Categorical(probs=probs.detach()).sample()
                q = torch.min(self.q1.counterfactual(obs_critic, act), self.q2.counterfactual(obs_critic, act))
            else:
                q = torch.min(self.q1(obs_critic), self.q2(obs_critic))
        actor_loss = (probs * (alpha * logp - q)).sum(-1).sum(-1).mean()
        loss = actor_loss if bc is None else actor_loss + bc[2] * self.clone_loss(bc[0], bc[1])
        self.actor_opt.zero_grad()
        loss.backward()
        self.actor_opt.step()
        entropy = -(probs.detach() * logp.detach()).sum(-1)               # (B, K)
        alpha_loss = (self.log_alpha * (entropy - self.target_entropy)).mean()   # eq. 11
        self.alpha_opt.zero_grad()
        alpha_loss.backward()
        self.alpha_opt.step()
        return {"actor_loss": actor_loss.item(), "entropy": entropy.mean().item(), "alpha_loss": alpha_loss.item()}

    # ---------------------------------------------------------------- state
    def state_dict(self) -> dict:
        return {"actor": self.actor.state_dict(), "q1": self.q1.state_dict(), "q2": self.q2.state_dict(),
                "q1_t": self.q1_t.state_dict(), "q2_t": self.q2_t.state_dict(),
                "log_alpha": self.log_alpha.detach().clone(), "actor_opt": self.actor_opt.state_dict(),
                "critic_opt": self.critic_opt.state_dict(), "alpha_opt": self.alpha_opt.state_dict(),
                "updates": self.updates}

    def load_state_dict(self, state: dict) -> None:
        for name in ("actor", "q1", "q2", "q1_t", "q2_t"):
            getattr(self, name).load_state_dict(state[name])
        with torch.no_grad():
            self.log_alpha.copy_(state["log_alpha"])
        for name in ("actor_opt", "critic_opt", "alpha_opt"):
            getattr(self, name).load_state_dict(state[name])
        self.updates = int(state["updates"])
