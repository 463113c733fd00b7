"""The policy networks that /local_nav runs (torch, nothing from the trainer): the squashed
Gaussian actor of the gait actors and residual gaits, the Adaptors' networks (decentralized
per-joint CNNs, the centralized heads, and the heads over the state alone: ``adaptor_net``), and the scaling between [-1, 1] actions and an
env's box. The learning code (cobra_local_nav.learning: sac.py, discrete_sac.py,
adaptors.py) trains these same classes; a policy file holds their state_dicts.

SAC's actor: Haarnoja et al., "Soft Actor-Critic Algorithms and Applications"
(arXiv:1812.05905), eqs. 11 and 21 (learning/sac.py has the whole algorithm).
"""

from __future__ import annotations

import math

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

LOG_STD_MIN, LOG_STD_MAX = -5.0, 2.0


def mlp(sizes, out_act=None, layer_norm: bool = False) -> nn.Sequential:
    layers = []
    for i, (a, b) in enumerate(zip(sizes[:-1], sizes[1:])):
        layers.append(nn.Linear(a, b))
        if i < len(sizes) - 2:
            if layer_norm:
                layers.append(nn.LayerNorm(b))
            layers.append(nn.ReLU())
    if out_act is not None:
        layers.append(out_act)
    return nn.Sequential(*layers)


def squashed_log_prob(u, mu, log_std):
    """log pi(tanh u) for u ~ N(mu, exp(log_std)), summed over the action (eq. 21, with the
    stable form log(1 - tanh(u)^2) = 2 (log 2 - u - softplus(-2 u)))."""
    log_prob = (-0.5 * ((u - mu) / log_std.exp()) ** 2 - log_std - 0.5 * math.log(2 * math.pi)).sum(-1)
    return log_prob - (2 * (math.log(2) - u - F.softplus(-2 * u))).sum(-1)


class SquashedGaussianActor(nn.Module):
    def __init__(self, obs_dim: int, act_dim: int, hidden=(256, 256)):
        super().__init__()
        self.body = mlp([obs_dim, *hidden], nn.ReLU())
        self.mu = nn.Linear(hidden[-1], act_dim)
        self.log_std = nn.Linear(hidden[-1], act_dim)

    def forward(self, obs: torch.Tensor, deterministic: bool = False, eps: torch.Tensor | None = None):
        """(action in [-1, 1], log pi(action|obs)) per eqs. 11 and 21; ``eps`` is the standard
        normal draw of eq. 11 when the caller has its own (colored_noise: correlated in time)."""
        a, log_prob, _ = self.sample(obs, deterministic, eps)
        return a, log_prob

    def sample(self, obs: torch.Tensor, deterministic: bool = False, eps: torch.Tensor | None = None):
        """forward's (action, log pi) and the deterministic action tanh(mu(s)) of the same
        pass (the actor loss's regularizers need both: one pass instead of two)."""
        h = self.body(obs)
        mu = self.mu(h)
        log_std = torch.clamp(self.log_std(h), LOG_STD_MIN, LOG_STD_MAX)
        std = log_std.exp()
        if eps is None and not deterministic:
            eps = torch.randn_like(mu)
        u = mu if deterministic else mu + std * eps                            # eq. 11
        mean = torch.tanh(mu)
        return (mean if deterministic else torch.tanh(u)), squashed_log_prob(u, mu, log_std), mean


    def log_prob(self, obs: torch.Tensor, a: torch.Tensor, spread_only: bool = False) -> torch.Tensor:
        """log pi(a|obs) of given actions in (-1, 1) (eq. 21 at u = atanh a), for cloning;
        ``spread_only``: its gradient reaches only the log-std head (mean and body held)."""
        h = self.body(obs)
        mu, h_std = (self.mu(h).detach(), h.detach()) if spread_only else (self.mu(h), h)
        log_std = torch.clamp(self.log_std(h_std), LOG_STD_MIN, LOG_STD_MAX)
        return squashed_log_prob(torch.atanh(torch.clamp(a, -0.995, 0.995)), mu, log_std)


def act(actor: SquashedGaussianActor, obs: np.ndarray, deterministic: bool = False,
        eps: np.ndarray | None = None) -> np.ndarray:
    """One action in [-1, 1] for one observation (numpy in, numpy out); ``eps``: eq. 11's draw."""
    with torch.no_grad():
        e = None if eps is None else torch.as_tensor(eps, dtype=torch.float32).unsqueeze(0)
        a, _ = actor(torch.as_tensor(obs, dtype=torch.float32).unsqueeze(0), deterministic, e)
    return a.squeeze(0).numpy()


def scale_action(a: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """[-1, 1] -> [low, high], elementwise."""
    return low + 0.5 * (np.asarray(a) + 1.0) * (high - low)


def unscale_action(x: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """[low, high] -> [-1, 1], the inverse of scale_action."""
    return 2.0 * (np.asarray(x, dtype=float) - low) / (high - low) - 1.0


# ---------------------------------------------------------------- the Adaptors (phase 2)
STATE_DIM = 21


def joint_taxels(link_of_taxel: np.ndarray, n_joints: int, reach: int = 0) -> np.ndarray:
    """(K, P) taxel ids of links j and j + 1 for each joint j (with ``reach`` r > 0, of links
    j - r .. j + 1 + r, those that exist), padded with -1 to the longest."""
    groups = [np.flatnonzero((link_of_taxel >= j - reach) & (link_of_taxel <= j + 1 + reach)) for j in range(n_joints)]
    width = max(len(g) for g in groups)
    out = np.full((n_joints, width), -1, dtype=np.int64)
    for j, g in enumerate(groups):
        out[j, :len(g)] = g
    return out


def split_obs(flat: torch.Tensor, history: int, n_taxels: int):
    """(state (B, 21), taxels (B, H, T)) from flat observations."""
    return flat[:, :STATE_DIM], flat[:, STATE_DIM:STATE_DIM + history * n_taxels].view(-1, history, n_taxels)


def split_force(flat: torch.Tensor, history: int, n_taxels: int, n_links: int) -> torch.Tensor:
    """(B, H, L, 3) the links' resultant contact forces (N, odom frame), CobraAdaptive-v0's
    ``tactile_force``, which gymnasium's flatten puts after the taxels."""
    start = STATE_DIM + history * n_taxels
    return flat[:, start:start + history * n_links * 3].view(-1, history, n_links, 3)


def force_summary(force: torch.Tensor) -> torch.Tensor:
    """(..., 3) resultant forces -> (..., 3): the sine and cosine of its tilt from the vertical
    (what tells the slope; 0, 0 without contact) and log(1 + |F|). Yaw-free."""
    norm = force.norm(dim=-1, keepdim=True)
    unit = force / norm.clamp(min=1e-6)
    return torch.cat([unit[..., :2].norm(dim=-1, keepdim=True), unit[..., 2:], torch.log1p(norm)], -1)


def force_frames(force: torch.Tensor) -> torch.Tensor:
    """(..., 3) -> (..., 2): the horizontal and the vertical part of each force, as sign * log(1 + |f|)."""
    hv = torch.stack([force[..., :2].norm(dim=-1), force[..., 2]], -1)
    return torch.sign(hv) * torch.log1p(hv.abs())


FORCE_PER_JOINT = 3          # a joint's force features: the force_summary of its links over the
                             # history, then 2 a frame for each of its links (force_frames)


class DecentralizedAdaptors(nn.Module):
    """decSAC's actor. With ``force``, joint j also reads its two links' resultant contact forces
    (the skin's own, from CobraAdaptive-v0's ``tactile_force``): their tilt summed over the history
    and each frame's horizontal and vertical parts, beside its CNN's features. With ``reach`` r > 0
    joint j reads links j - r .. j + 1 + r (``groups`` from joint_taxels with the same reach; a
    link past the body's ends reads as no force): a wider patch of skin, still its own."""

    def __init__(self, groups: np.ndarray, history: int, n_taxels: int, n_gaits: int, channels: int = 8,
                 force: bool = False, reach: int = 0):
        super().__init__()
        K, P = groups.shape
        self.K, self.history, self.n_taxels, self.force, self.reach = K, history, n_taxels, bool(force), int(reach)
        extra = FORCE_PER_JOINT + 2 * (2 + 2 * self.reach) * history if force else 0
        idx = torch.as_tensor(np.where(groups < 0, n_taxels, groups))       # -1 -> a zero column
        self.register_buffer("idx", idx.reshape(-1))
        c = channels
        self.conv = nn.Sequential(
            nn.Conv2d(K, K * c, (3, 9), stride=(1, 9), padding=(1, 0), groups=K), nn.ReLU(),   # ring patches
            nn.Conv2d(K * c, K * c, (3, 2), stride=(2, 1), padding=(1, 0), groups=K), nn.ReLU(),
            nn.AdaptiveAvgPool2d((2, 2)))
        self.head = nn.Sequential(nn.Conv1d(K * (c * 4 + extra), K * 32, 1, groups=K), nn.ReLU(),
                                  nn.Conv1d(K * 32, K * n_gaits, 1, groups=K))
        self.n_gaits = n_gaits

    def forward(self, flat: torch.Tensor) -> torch.Tensor:
        """(B, K, m) logits, joint j from its own links' taxels only."""
        _, tax = split_obs(flat, self.history, self.n_taxels)
        tax = torch.log1p(torch.clamp(tax, min=0.0))
        tax = torch.cat([tax, torch.zeros_like(tax[..., :1])], dim=-1)      # the padding column
        B = tax.shape[0]
        local = tax[..., self.idx].view(B, self.history, self.K, -1).permute(0, 2, 1, 3)   # (B, K, H, P)
        h = self.conv(local).view(B, self.K, -1)                            # (B, K, c*4), per group
        if self.force:
            f = split_force(flat, self.history, self.n_taxels, self.K + 1)  # (B, H, K+1, 3)
            padded = nn.functional.pad(f, (0, 0, self.reach, self.reach))   # no force past the ends
            pair = padded.unfold(2, 2 + 2 * self.reach, 1).transpose(3, 4)  # (B, H, K, 2 + 2r, 3): links j-r..j+1+r
            h = torch.cat([h, force_summary(pair.sum((1, 3))),
                           force_frames(pair).permute(0, 2, 1, 3, 4).reshape(B, self.K, -1)], -1)
        return self.head(h.reshape(B, -1, 1)).view(B, self.K, self.n_gaits)     # group-major channels


def skin_conv(channels: int) -> nn.Sequential:
    """The whole skin's history (B, 1, H, T) -> (B, channels, 2, 12): ring patches, then 3x3."""
    c = channels
    return nn.Sequential(
        nn.Conv2d(1, c, (3, 9), stride=(1, 9), padding=(1, 0)), nn.ReLU(),                # ring patches
        nn.Conv2d(c, c, (3, 3), stride=(2, 2), padding=(1, 1)), nn.ReLU(),
        nn.AdaptiveAvgPool2d((2, 12)))


def skin_and_state(conv: nn.Module, flat: torch.Tensor, history: int, n_taxels: int) -> torch.Tensor:
    """(B, 24 c + 21): the skin CNN's features joined with the robot state."""
    state, tax = split_obs(flat, history, n_taxels)
    return torch.cat([conv(torch.log1p(torch.clamp(tax, min=0.0)).unsqueeze(1)).flatten(1), state], dim=-1)


class CentralizedHeads(nn.Module):
    """The centralized critic, and the centralized SAC's actor. With ``force``, it also reads the
    force_summary of each link's and of the whole skin's resultant contact force over the history."""

    def __init__(self, history: int, n_taxels: int, n_heads: int, n_options: int, channels: int = 16,
                 hidden: int = 256, force: bool = False):
        super().__init__()
        self.history, self.n_taxels, self.K, self.m, self.force = history, n_taxels, n_heads, n_options, bool(force)
        extra = 3 * (n_heads + 2) if force else 0
        self.conv = skin_conv(channels)
        self.mlp = nn.Sequential(nn.Linear(channels * 24 + STATE_DIM + extra, hidden), nn.ReLU(),
                                 nn.Linear(hidden, hidden), nn.ReLU(), nn.Linear(hidden, n_heads * n_options))

    def forward(self, flat: torch.Tensor) -> torch.Tensor:
        """(B, K, m): whole-skin history + robot state -> K heads of m values."""
        x = skin_and_state(self.conv, flat, self.history, self.n_taxels)
        if self.force:
            per_link = split_force(flat, self.history, self.n_taxels, self.K + 1).sum(1)     # (B, K+1, 3)
            x = torch.cat([x, force_summary(per_link).flatten(1), force_summary(per_link.sum(1))], -1)
        return self.mlp(x).view(-1, self.K, self.m)


class StateHeads(nn.Module):
    """An ablation of the Adaptors, not the paper's: K factorized heads of m logits over the 21-D
    robot state alone (joints, IMU, goal), no skin. It reads what the tilt switch reads (the
    body's pose follows from the IMU and the joints), so it says what a clone of it gains
    without the skin's 2070 inputs to overfit."""

    def __init__(self, n_heads: int, n_options: int, hidden: int = 256):
        super().__init__()
        self.K, self.m = n_heads, n_options
        self.mlp = mlp([STATE_DIM, hidden, hidden, n_heads * n_options])

    def forward(self, flat: torch.Tensor) -> torch.Tensor:
        """(B, K, m) from the state part of flat observations."""
        return self.mlp(flat[:, :STATE_DIM]).view(-1, self.K, self.m)


ADAPTOR_ARCHS = ("dec", "central", "state")


def check_reach(arch: str, reach) -> None:
    """ValueError unless ``reach`` (the links a decSAC joint reads beyond its two on each side) is
    an integer >= 0, and 0 for every actor but ``dec``."""
    if isinstance(reach, bool) or not isinstance(reach, int) or reach < 0 or (reach and arch != "dec"):
        raise ValueError(f"adaptors: reach must be an integer >= 0, and > 0 for arch dec only; got {reach!r} ({arch!r})")


def adaptor_net(arch: str, history: int, n_taxels: int, n_heads: int, n_options: int,
                link_of_taxel: np.ndarray, force: bool = False, reach: int = 0) -> nn.Module:
    """The Adaptors' actor ``arch``: ``dec`` (decSAC: each joint its two links' taxels, or with
    ``reach`` r links j - r .. j + 1 + r), ``central`` (the centralized SAC: the whole skin and the
    state) or ``state`` (StateHeads); ``force``: dec and central also read the links' resultant
    contact forces (``tactile_force``)."""
    check_reach(arch, reach)
    if arch == "dec":
        return DecentralizedAdaptors(joint_taxels(link_of_taxel, n_heads, reach), history, n_taxels, n_options,
                                     force=force, reach=reach)
    if arch == "central":
        return CentralizedHeads(history, n_taxels, n_heads, n_options, force=force)
    if arch == "state":
        return StateHeads(n_heads, n_options)
    raise ValueError(f"adaptors: arch must be one of {list(ADAPTOR_ARCHS)}, got {arch!r}")
