"""Soft Actor-Critic for continuous actions, in the spirit of CleanRL's single-file version.

Haarnoja et al., "Soft Actor-Critic Algorithms and Applications" (arXiv:1812.05905); equation
numbers below are that paper's.
- Twin soft Q-functions with target copies (Polyak averaging, rate tau). Soft Bellman target
  (eq. 3 with the clipped double-Q of TD3):
      y = r + gamma (1 - done) [min_i Q'_i(s', a') - alpha log pi(a'|s')],  a' ~ pi(.|s')
  critic loss J_Q = 1/2 E[(Q_i(s, a) - y)^2]                                    (eq. 5)
- Actor: a tanh-squashed Gaussian, a = tanh(u), u ~ N(mu(s), sigma(s)), sampled with the
  reparameterization trick (eq. 11); its log-likelihood
      log pi(a|s) = log N(u; mu, sigma) - sum_j log(1 - tanh(u_j)^2)            (eq. 21)
  actor loss J_pi = E[alpha log pi(a|s) - min_i Q_i(s, a)]                      (eq. 7)
- Temperature: J(alpha) = E[-alpha (log pi(a|s) + H_target)]                    (eq. 18)
  with the usual H_target = -dim(A); optimized through log alpha.
Actions live in [-1, 1]^d; ``scale_action`` maps them onto an env's box.
Options for a residual action (cobra_local_nav.residual; README "Phase 1"): ``zero_mean_init``
starts the actor's mean layer at zero, so that its deterministic action is 0 (the base gait)
and ``init_log_std`` sets its first spread; ``layer_norm`` puts LayerNorm after each hidden
layer of the critics (as in DroQ / CrossQ, which keeps several updates per env step stable).

Implementation (speed only; the same losses and equations): Adam's fused kernel, the
actor's loss through the critics' values without their parameters' gradients (which the
plain version computes and throws away), one backward pass for the actor's and the
temperature's losses, the regularizers' deterministic action from the sampling pass (not
a second one), the Polyak step as one foreach lerp, one conversion of the stats.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

from cobra_local_nav.networks import SquashedGaussianActor, mlp

FAST_ADAM = {"fused": True, "foreach": None}      # the Adam kernel of the learner's optimizers


@dataclass(frozen=True)
class SACConfig:
    hidden: tuple = (256, 256)
    lr: float = 3e-4
    actor_lr: float | None = None          # the actor's own step (None: lr); smaller when it starts
                                           # as a trained gait whose critics are new (a fine-tune)
    gamma: float = 0.99
    tau: float = 0.005
    batch_size: int = 256
    init_alpha: float = 0.2
    target_entropy: float | None = None    # None: -dim(A)
    bc_loss: str = "log_prob"              # cloning loss: "log_prob" (-log pi(a|s)) or "mse"
                                           # (|tanh(mu(s)) - a|^2: the deterministic action's error)
    autotune: bool = True
    layer_norm: bool = False               # LayerNorm in the critics' hidden layers
    zero_mean_init: bool = False           # the actor's mean layer starts at zero (a residual's base)
    init_log_std: float | None = None      # the actor's first log-std (its bias; weights zeroed)
    smooth_weight: float = 0.0             # lambda_T of CAPS' temporal smoothness term (below; 0: off)
    prior_weight: float = 0.0              # a pull of the deterministic action toward the prior's:
                                           # 0 (a residual's base), or the gait the run started
                                           # from (set_prior; below; 0: off)


class TwinQ(nn.Module):
    def __init__(self, obs_dim: int, act_dim: int, hidden=(256, 256), layer_norm: bool = False):
        super().__init__()
        self.q1 = mlp([obs_dim + act_dim, *hidden, 1], layer_norm=layer_norm)
        self.q2 = mlp([obs_dim + act_dim, *hidden, 1], layer_norm=layer_norm)

    def forward(self, obs, act):
        x = torch.cat([obs, act], dim=-1)
        return self.q1(x).squeeze(-1), self.q2(x).squeeze(-1)


def _plain_adam(state: dict) -> dict:
    """An Adam state_dict with the kernel flags of a plain ``torch.optim.Adam`` (the same
    numbers and keys), so that checkpoints read the same whichever kernel wrote them."""
    return {**state, "param_groups": [{**g, "fused": None, "foreach": None} for g in state["param_groups"]]}


class SAC:
    """The learner's networks and one gradient step (``update``)."""

    def __init__(self, obs_dim: int, act_dim: int, config: SACConfig = SACConfig(), seed: int = 0):
        torch.manual_seed(seed)
        self.config, self.obs_dim, self.act_dim = config, obs_dim, act_dim
        self.actor = SquashedGaussianActor(obs_dim, act_dim, config.hidden)
        with torch.no_grad():
            if config.zero_mean_init:          # a = tanh(0) = 0: the residual's base exactly
                self.actor.mu.weight.zero_()
                self.actor.mu.bias.zero_()
            self.reset_log_std()
        self.critic = TwinQ(obs_dim, act_dim, config.hidden, config.layer_norm)
        self.critic_target = TwinQ(obs_dim, act_dim, config.hidden, config.layer_norm)
        self.critic_target.load_state_dict(self.critic.state_dict())
        for p in self.critic_target.parameters():
            p.requires_grad_(False)
        self.log_alpha = torch.tensor(math.log(config.init_alpha), requires_grad=True)
        self.target_entropy = -float(act_dim) if config.target_entropy is None else config.target_entropy
        # Adam with its fused kernel; checkpoints keep a plain Adam's param groups (state_dict).
        self.actor_opt = torch.optim.Adam(self.actor.parameters(), lr=config.lr if config.actor_lr is None
                                          else config.actor_lr, **FAST_ADAM)
        self.critic_opt = torch.optim.Adam(self.critic.parameters(), lr=config.lr, **FAST_ADAM)
        self.alpha_opt = torch.optim.Adam([self.log_alpha], lr=config.lr, **FAST_ADAM)
        self.updates = 0
        self.prior = None                      # the prior_weight term's anchor (None: action 0)
        self._views()

    def set_prior(self, actor: nn.Module) -> None:
        """Anchor the prior_weight term at ``actor``'s deterministic action (a frozen copy): a
        fine-tune from a shipped gait is pulled toward that gait, as a run from zero is pulled
        toward its base."""
        import copy
        self.prior = copy.deepcopy(actor).requires_grad_(False).eval()

    def reset_log_std(self) -> None:
        """The actor's spread to ``init_log_std`` (if set): its first one, and again after it
        was loaded from a trained gait (the trainer), whose own spread is too narrow to explore."""
        if self.config.init_log_std is not None:
            with torch.no_grad():
                self.actor.log_std.weight.zero_()
                self.actor.log_std.bias.fill_(float(self.config.init_log_std))

    def _views(self) -> None:
        """The parameter lists of the Polyak step (updated in place by the optimizers and
        load_state_dict, so these follow them)."""
        self._critic_params = list(self.critic.parameters())
        self._target_params = list(self.critic_target.parameters())

    @property
    def alpha(self) -> float:
        return float(self.log_alpha.detach().exp())

    def clone_loss(self, obs: torch.Tensor, act: torch.Tensor) -> torch.Tensor:
        """Per-sample cloning loss of the teacher's actions ``act`` (config.bc_loss):
        -log pi(a|s), whose noise sets the actor's spread, or the squared error of the
        deterministic action tanh(mu(s)), the regression onto the teacher's mean action,
        plus -log pi(a|s) for the log-std head alone (the spread fits the teacher's noise,
        so that the actor explores as the warm-up did, not with its initial std of ~1)."""
        if self.config.bc_loss == "mse":
            a_pi, _ = self.actor(obs, deterministic=True)
            return ((a_pi - act) ** 2).sum(-1) - self.actor.log_prob(obs, act, spread_only=True)
        return -self.actor.log_prob(obs, act)

    def clone_update(self, batch: dict) -> float:
        """One behaviour-cloning step on the batch's actions (a warm start from a teacher's data)."""
        loss = self.clone_loss(batch["obs"], batch["act"]).mean()
        self.actor_opt.zero_grad()
        loss.backward()
        self.actor_opt.step()
        return loss.item()

    def update(self, batch: dict, actor: bool = True, demo: dict | None = None, bc_weight: float = 0.0,
               bc_filter: bool = True) -> dict:
        """One SAC step; ``actor=False`` updates the critics only (policy evaluation). With a
        ``demo`` batch (teacher transitions), the actor loss adds ``bc_weight`` x the
        cloning loss (Q-filtered unless ``bc_filter`` is False)."""
        obs, act, rew = batch["obs"], batch["act"], batch["rew"]
        nxt, done = batch["next_obs"], batch["done"]
        alpha = self.log_alpha.detach().exp()
        gamma = self.config.gamma
        # Critic: soft Bellman target with the clipped double Q (eqs. 3, 5).
        with torch.no_grad():
            a2, logp2 = self.actor(nxt)
            q1t, q2t = self.critic_target(nxt, a2)
            y = rew + gamma * (1.0 - done) * (torch.min(q1t, q2t) - alpha * logp2)
        q1, q2 = self.critic(obs, act)
        critic_loss = 0.5 * (F.mse_loss(q1, y) + F.mse_loss(q2, y))
        self.critic_opt.zero_grad(set_to_none=True)
        critic_loss.backward()
        self.critic_opt.step()
        if not actor:
            self._polyak()
            with torch.no_grad():
                critic_loss, q = torch.stack([critic_loss, q1.mean()]).tolist()
            return {"critic_loss": critic_loss, "q": q, "alpha": self.alpha}
        # Actor (eq. 7), through the reparameterized sample (eq. 11); the critics' parameters
        # are held (their gradient would be thrown away).
        a, logp, a_now = self.actor.sample(obs)         # a_now = tanh(mu(s)), for the regularizers
        held = {k: v.detach() for k, v in self.critic.named_parameters()}
        q1p, q2p = torch.func.functional_call(self.critic, held, (obs, a))
        actor_loss = (alpha * logp - torch.min(q1p, q2p)).mean()
        if self.config.smooth_weight > 0:
            # Temporal smoothness (Mysore et al. 2021, "Regularizing Action Policies for Smooth
            # Control with Reinforcement Learning" (CAPS), eq. 4): the deterministic action
            # should not jump between consecutive states, ||pi(s) - pi(s')||^2.
            a_next, _ = self.actor(nxt, deterministic=True)
            actor_loss = actor_loss + self.config.smooth_weight * (a_now - a_next).pow(2).sum(-1).mean()
        if self.config.prior_weight > 0:
            # A residual's prior: the base gait (action 0) until the critics say otherwise,
            # beta ||tanh(mu(s)) - a_0(s)||^2, with a_0 = 0, or the deterministic action of the
            # gait a fine-tune started from (set_prior): the policy regularization of behaviour-regularized
            # actor-critic (Wu et al. 2019, "Behavior Regularized Offline Reinforcement
            # Learning"), with the base as the behaviour policy and a squared distance as the
            # divergence. The mean moves by about dQ/da / (2 beta), so a critic that is still
            # poorly fit cannot carry the gait far from its base.
            a_0 = 0.0
            if self.prior is not None:
                with torch.no_grad():
                    a_0, _ = self.prior(obs, deterministic=True)
            actor_loss = actor_loss + self.config.prior_weight * (a_now - a_0).pow(2).sum(-1).mean()
        bc_frac = 0.0
        if demo is not None and bc_weight > 0:
            # Behaviour cloning with the Q-filter (Nair et al. 2018, "Overcoming Exploration
            # in RL with Demonstrations", eq. 6): clone the teacher's action only in the states
            # where the critics rate it above the actor's own, so the actor can outgrow it.
            better = torch.ones(len(demo["obs"]))
            if bc_filter:
                with torch.no_grad():
                    a_pi, _ = self.actor(demo["obs"], deterministic=True)
                    better = (torch.min(*self.critic(demo["obs"], demo["act"]))
                              > torch.min(*self.critic(demo["obs"], a_pi))).float()
            bc = (better * self.clone_loss(demo["obs"], demo["act"])).mean()
            actor_loss = actor_loss + bc_weight * bc
            bc_frac = better.mean().item()
        self.actor_opt.zero_grad(set_to_none=True)
        # Temperature (eq. 18): its loss sees log pi detached and the actor's sees alpha
        # detached, so one backward pass gives both gradients.
        alpha_loss = torch.zeros(())
        if self.config.autotune:
            alpha_loss = -(self.log_alpha * (logp.detach() + self.target_entropy)).mean()
            self.alpha_opt.zero_grad(set_to_none=True)
            (actor_loss + alpha_loss).backward()
            self.alpha_opt.step()
        else:
            actor_loss.backward()
        self.actor_opt.step()
        self._polyak()
        with torch.no_grad():
            critic_loss, actor_loss, alpha_loss, entropy, q = torch.stack(
                [critic_loss, actor_loss, alpha_loss, -logp.mean(), q1.mean()]).tolist()
        return {"critic_loss": critic_loss, "actor_loss": actor_loss,
                "alpha_loss": alpha_loss, "alpha": self.alpha, "entropy": entropy,
                "bc_frac": bc_frac,
                "q": q}

    def _polyak(self) -> None:
        """Polyak averaging of the target critic, pt <- pt + tau (p - pt) = (1 - tau) pt + tau p;
        counts the update."""
        with torch.no_grad():
            torch._foreach_lerp_(self._target_params, self._critic_params, self.config.tau)
        self.updates += 1

    # ---------------------------------------------------------------- state
    def state_dict(self) -> dict:
        return {"actor": self.actor.state_dict(), "critic": self.critic.state_dict(),
                "critic_target": self.critic_target.state_dict(), "log_alpha": self.log_alpha.detach().clone(),
                "actor_opt": _plain_adam(self.actor_opt.state_dict()),
                "critic_opt": _plain_adam(self.critic_opt.state_dict()),
                "alpha_opt": _plain_adam(self.alpha_opt.state_dict()), "updates": self.updates,
                "target_entropy": torch.tensor(self.target_entropy)}

    def load_state_dict(self, state: dict) -> None:
        self.actor.load_state_dict(state["actor"])
        self.critic.load_state_dict(state["critic"])
        self.critic_target.load_state_dict(state["critic_target"])
        with torch.no_grad():
            self.log_alpha.copy_(state["log_alpha"])
        for opt, key in ((self.actor_opt, "actor_opt"), (self.critic_opt, "critic_opt"), (self.alpha_opt, "alpha_opt")):
            opt.load_state_dict(state[key])
            for group in opt.param_groups:              # the saved groups name the kernel: ours again
                group.update(FAST_ADAM)
        self.updates = int(state["updates"])
        if "target_entropy" in state:                    # set by the trainer's warm start
            self.target_entropy = float(state["target_entropy"])
        self._views()


def colored_noise(beta: float, steps: int, dim: int, rng: np.random.Generator) -> np.ndarray:
    """(steps, dim) Gaussian noise with power spectrum ~ 1/f^beta along the steps, each column
    of zero mean and unit variance: beta 0 is white, 1 pink, 2 red (Eberhard et al., "Pink
    Noise Is All You Need", ICLR 2023: exploration correlated in time, for actions held long)."""
    if steps < 2:
        return rng.standard_normal((steps, dim))
    f = np.fft.rfftfreq(steps)
    f[0] = f[1]                                          # no infinite power at f = 0
    amp = f ** (-beta / 2.0)
    spec = amp[:, None] * (rng.standard_normal((len(f), dim)) + 1j * rng.standard_normal((len(f), dim)))
    x = np.fft.irfft(spec, n=steps, axis=0)
    x -= x.mean(axis=0)
    return x / np.maximum(x.std(axis=0), 1e-12)
