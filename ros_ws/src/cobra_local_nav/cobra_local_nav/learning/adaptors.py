"""The tactile Adaptors' networks (paper section 3.3, Fig. 5c and 8), for DiscreteSAC.

All of them read the flat observation of CobraAdaptive-v0 (gymnasium's flatten of its Dict:
the 21-D state, then the (H, T) taxel history row by row) and treat taxels x time as an
image, the paper's "computer-vision-style" processing. Forces (N) enter as log(1 + f). The
first convolution takes each ring of 9 taxels as one patch (kernel 3 frames x 9 taxels,
stride 9 along the taxels, as a vision transformer's patch embedding): a ring's pattern
around the body is what tells rolling from sidewinding (README "Tactile skin"), and it keeps
an update of the twin critics on a batch of 128 near 20 ms on one core.
- ``DecentralizedAdaptors`` (decSAC's actor): one small CNN per joint j, over the history of
  the taxels of the two links beside it (links j and j + 1); it sees nothing else. The 11
  CNNs run as one grouped convolution (separate weights, one kernel call).
- ``CentralizedHeads`` (the centralized critic, and the actor of the centralized SAC): a CNN
  over the whole skin's history, joined with the robot state, with K factorized heads of m
  outputs (one per joint: logits for an actor, Q-values for a critic).
- ``JointActionCritic`` (the ``critic: joint`` variant): the same CNN and state, joined with
  the one-hot choices of all K joints, to one Q(s, a_1..a_K). Its ``counterfactual`` gives,
  for each joint j and option g, Q with joint j switched to g and the others kept: what a
  decentralized actor's choice is worth given what the other joints do (the centralized
  critic of MADDPG, Lowe et al. 2017, and COMA, Foerster et al. 2018). The per-head critic
  above can only average over the other joints' choices.
"""

from __future__ import annotations

import numpy as np
import torch
from torch import nn

from cobra_local_nav.learning.discrete_sac import JointActionQ

STATE_DIM = 21


def joint_taxels(link_of_taxel: np.ndarray, n_joints: int) -> np.ndarray:
    """(K, P) taxel ids of links j and j + 1 for each joint j, padded with -1 to the longest."""
    groups = [np.flatnonzero((link_of_taxel == j) | (link_of_taxel == j + 1)) for j in range(n_joints)]
    width = max(len(g) for g in groups)
    out = np.full((n_joints, width), -1, dtype=np.int64)
    for j, g in enumerate(groups):
        out[j, :len(g)] = g
    return out


def split_obs(flat: torch.Tensor, history: int, n_taxels: int):
    """(state (B, 21), taxels (B, H, T)) from flat observations."""
    return flat[:, :STATE_DIM], flat[:, STATE_DIM:STATE_DIM + history * n_taxels].view(-1, history, n_taxels)


class DecentralizedAdaptors(nn.Module):
    def __init__(self, groups: np.ndarray, history: int, n_taxels: int, n_gaits: int, channels: int = 8):
        super().__init__()
        K, P = groups.shape
        self.K, self.history, self.n_taxels = K, history, n_taxels
        idx = torch.as_tensor(np.where(groups < 0, n_taxels, groups))       # -1 -> a zero column
        self.register_buffer("idx", idx.reshape(-1))
        c = channels
        self.conv = nn.Sequential(
            nn.Conv2d(K, K * c, (3, 9), stride=(1, 9), padding=(1, 0), groups=K), nn.ReLU(),   # ring patches
            nn.Conv2d(K * c, K * c, (3, 2), stride=(2, 1), padding=(1, 0), groups=K), nn.ReLU(),
            nn.AdaptiveAvgPool2d((2, 2)))
        self.head = nn.Sequential(nn.Conv1d(K * c * 4, K * 32, 1, groups=K), nn.ReLU(),
                                  nn.Conv1d(K * 32, K * n_gaits, 1, groups=K))
        self.n_gaits = n_gaits

    def forward(self, flat: torch.Tensor) -> torch.Tensor:
        """(B, K, m) logits, joint j from its own two links' taxels only."""
        _, tax = split_obs(flat, self.history, self.n_taxels)
        tax = torch.log1p(torch.clamp(tax, min=0.0))
        tax = torch.cat([tax, torch.zeros_like(tax[..., :1])], dim=-1)      # the padding column
        B = tax.shape[0]
        local = tax[..., self.idx].view(B, self.history, self.K, -1).permute(0, 2, 1, 3)   # (B, K, H, P)
        h = self.conv(local)                                                # (B, K*c, 2, 2), per group
        h = h.view(B, self.K, -1).reshape(B, -1, 1)                         # group-major channels
        return self.head(h).view(B, self.K, self.n_gaits)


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
    def __init__(self, history: int, n_taxels: int, n_heads: int, n_options: int, channels: int = 16,
                 hidden: int = 256):
        super().__init__()
        self.history, self.n_taxels, self.K, self.m = history, n_taxels, n_heads, n_options
        self.conv = skin_conv(channels)
        self.mlp = nn.Sequential(nn.Linear(channels * 24 + STATE_DIM, hidden), nn.ReLU(),
                                 nn.Linear(hidden, hidden), nn.ReLU(), nn.Linear(hidden, n_heads * n_options))

    def forward(self, flat: torch.Tensor) -> torch.Tensor:
        """(B, K, m): whole-skin history + robot state -> K heads of m values."""
        return self.mlp(skin_and_state(self.conv, flat, self.history, self.n_taxels)).view(-1, self.K, self.m)


class JointActionCritic(JointActionQ):
    """Q(s, a) of the whole joint action a = (a_1..a_K), each a_j one of m options."""

    def __init__(self, history: int, n_taxels: int, n_heads: int, n_options: int, channels: int = 16,
                 hidden: int = 256):
        super().__init__()
        self.history, self.n_taxels, self.K, self.m = history, n_taxels, n_heads, n_options
        self.conv = skin_conv(channels)
        self.trunk = nn.Sequential(nn.Linear(channels * 24 + STATE_DIM, hidden), nn.ReLU())
        self.head = nn.Sequential(nn.Linear(hidden + n_heads * n_options, hidden), nn.ReLU(), nn.Linear(hidden, 1))

    def q_of(self, flat: torch.Tensor, onehot: torch.Tensor) -> torch.Tensor:
        h = self.trunk(skin_and_state(self.conv, flat, self.history, self.n_taxels))    # the state, once
        B, N = onehot.shape[:2]
        return self.head(torch.cat([h[:, None].expand(B, N, -1), onehot.reshape(B, N, -1)], -1)).squeeze(-1)
