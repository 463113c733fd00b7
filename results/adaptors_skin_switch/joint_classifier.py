"""Can a learned reading of one joint's two links tell a descent better than the tilt threshold
(joint_reading.py: at best 0.92 of joint-steps right)? The data are joint_reading.py's: every
policy step of the whole-skin switch's episodes on the diagnostic fields (200000.., reset seeds
50000..: no evaluation uses them), the truth the patch under the joint (oracle.kinds_at_joints:
T3 or T5, a descent). Per joint-step, what one decSAC Adaptor may read about its links j, j + 1:
- ``force``: each of the last second's frames (10), each link's resultant contact force
  (cobra_local_nav.contact: the taxels' forces at their positions) as its horizontal and vertical
  parts (sign * log(1 + |f|)) and its tilt, and the pair's tilt;
- ``+ pitch``: also the pitch of the segment between the two links' centres now (the taxels'
  positions, which /tactile carries, place the links).
An MLP (2 x 64) per feature set, trained on the first half of the episodes and scored on the
second half (other fields), beside the threshold rule with its threshold chosen on the first half:

    COBRA_WORLDS=results/terrain_design/patchwork/worlds_draft.yaml .venv/bin/python \\
        results/adaptors_skin_switch/joint_classifier.py [EPISODES_PER_P_AND_HALF]
"""
import sys

import numpy as np
import torch

from cobra_local_nav.contact import tilt_deg
from cobra_local_nav.learning.oracle import SKIN_SWITCH, kinds_at_joints, tilt_switch
from cobra_local_nav.learning.rollout import make_env
from cobra_local_nav.library import LIBRARY_WAVE_T3

DESCENTS = ("T3", "T5")
half = int(sys.argv[1]) if len(sys.argv) > 1 else 10


def signed_log(x):
    return np.sign(x) * np.log1p(np.abs(x))


def collect(first: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(force features, pitch, step tilt, truth) of every joint-step that felt the ground."""
    feats, pitch, tilt, truth = [], [], [], []
    for terrain in ["P1", "P2", "P3", "P4", "P5", "P6"]:
        env = make_env({"id": "CobraAdaptive-v0", "kwargs": {"terrain": terrain, "episode_time": 30.0,
                                                             "mixing": "onehot", "library": list(LIBRARY_WAVE_T3),
                                                             "tactile_force": True}})
        per_step = env.get_wrapper_attr("frames_per_step")
        for k in range(first, first + half):
            obs, _ = env.reset(seed=50000 + k, options={"terrain_seed": 200000 + k})
            switch, done = tilt_switch(LIBRARY_WAVE_T3, **SKIN_SWITCH), False
            while not done:
                obs, _, terminated, truncated, _ = env.step(switch(env, obs))
                done = terminated or truncated
                h = env.get_wrapper_attr("link_force_history")()                   # (frames, links, 3)
                pair = h[:, :-1] + h[:, 1:]                                          # (frames, joints, 3)
                links = np.stack([h[:, :-1], h[:, 1:]], axis=2)                      # (frames, joints, 2, 3)
                parts = np.stack([np.linalg.norm(links[..., :2], axis=-1), links[..., 2]], -1)
                f = np.concatenate([signed_log(parts).reshape(*parts.shape[:2], -1),
                                    tilt_deg(links) / 30.0, tilt_deg(pair)[..., None] / 30.0], -1)
                f = f.transpose(1, 0, 2).reshape(pair.shape[1], -1)                  # (joints, frames * 7)
                pos = env.unwrapped.sim.link_positions()
                seg = pos[1:] - pos[:-1]
                p = np.degrees(np.arctan2(seg[:, 2], np.linalg.norm(seg[:, :2], axis=1)))
                felt = np.linalg.norm(pair[-per_step:].sum(0), axis=1) >= 1.0
                feats.append(f[felt])
                pitch.append(np.abs(p[felt]) / 30.0)
                tilt.append(tilt_deg(pair[-per_step:].sum(0))[felt])
                truth.append(np.array([kind in DESCENTS for kind in kinds_at_joints(env.unwrapped)])[felt])
        env.close()
    return np.concatenate(feats), np.concatenate(pitch), np.concatenate(tilt), np.concatenate(truth)


def fit_mlp(x: np.ndarray, y: np.ndarray, seed: int = 0):
    torch.manual_seed(seed)
    x, y = torch.as_tensor(x, dtype=torch.float32), torch.as_tensor(y, dtype=torch.float32)
    mean, std = x.mean(0), x.std(0) + 1e-6
    net = torch.nn.Sequential(torch.nn.Linear(x.shape[1], 64), torch.nn.ReLU(), torch.nn.Linear(64, 64),
                              torch.nn.ReLU(), torch.nn.Linear(64, 1))
    opt = torch.optim.Adam(net.parameters(), lr=1e-3, weight_decay=1e-4)
    gen = torch.Generator().manual_seed(seed)
    for _ in range(40):
        for idx in torch.randperm(len(x), generator=gen).split(256):
            loss = torch.nn.functional.binary_cross_entropy_with_logits(net((x[idx] - mean) / std).squeeze(-1), y[idx])
            opt.zero_grad()
            loss.backward()
            opt.step()
    return lambda z: (net((torch.as_tensor(z, dtype=torch.float32) - mean) / std).squeeze(-1) > 0).numpy()


def score(got: np.ndarray, truth: np.ndarray) -> str:
    right = got == truth
    return f"{right.mean():.3f} | {right[truth].mean():.3f} | {right[~truth].mean():.3f}"


if __name__ == "__main__":
    torch.set_num_threads(1)
    (fa, pa, ta, ya), (fb, pb, tb, yb) = collect(0), collect(half)
    best = max(range(5, 31), key=lambda th: ((ta > th) == ya).mean())
    print(f"training: {len(ya)} joint-steps ({ya.mean():.2f} on a descent), test: {len(yb)} ({yb.mean():.2f}); "
          f"fields 200000-{200000 + half - 1} and {200000 + half}-{200000 + 2 * half - 1}")
    print("| reading of joint j's two links (test fields) | decides right | on descents | on level ground |")
    print("|---|---|---|---|")
    print(f"| step tilt > {best} deg (threshold chosen on the training fields) | {score(tb > best, yb)} |")
    print(f"| MLP on the last second's forces | {score(fit_mlp(fa, ya)(fb), yb)} |")
    print(f"| MLP on the forces + the pair's pitch | "
          f"{score(fit_mlp(np.c_[fa, pa], ya)(np.c_[fb, pb]), yb)} |")
    print(f"| MLP on the pitch alone | {score(fit_mlp(pa[:, None], ya)(pb[:, None]), yb)} |")
