"""The tactile Adaptors' networks (paper section 3.3, Fig. 5c and 8), for DiscreteSAC. The two
that /local_nav runs (DecentralizedAdaptors, CentralizedHeads) live in cobra_local_nav.networks
with the runtime and are imported here; JointActionCritic, a critic, is training's own.

All of them read the flat observation of CobraAdaptive-v0 (gymnasium's flatten of its Dict:
the 21-D state, then the (H, T) taxel history row by row, then with ``tactile_force`` the
links' contact forces: networks.split_force) and treat taxels x time as an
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

import torch
from torch import nn

from cobra_local_nav.learning.discrete_sac import JointActionQ
from cobra_local_nav.networks import STATE_DIM, skin_and_state, skin_conv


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
