"""What the skin says of the ground under each link (ROS-free, numpy only): the resultant
contact force on the link, from the taxels' forces and positions alone.

A taxel reads a normal pressure (N) and /tactile gives its position (odom frame). The taxels
sit in rings around the links (cobra_sim.tactile.TaxelLayout), so a ring's centre is the mean
of its taxels' positions, and the force a taxel feels pushes the shell inward, along
(centre - taxel) / |centre - taxel|. Summed over a link, these give the resultant normal
force of its contacts, F (3,), in the odom frame: it is vertical on level ground and leans
by the ground's slope on a slope (friction, tangential, is not sensed). Its tilt from the
vertical, atan2(|F_xy|, F_z), follows the slope under the link: on the patchwork's fields the
median reading is 4, 8, 14, 17 and 25 degrees where the heightfield's slope under the link
lies in 0-5, 5-10, 10-15, 15-20 and 20-30 degrees, correlation 0.80, where the tilt of the plane
through the link positions correlates 0.33 (results/adaptors_skin_switch/README.md).

``link_forces`` is the one computation of it: CobraAdaptive-v0 calls it on every history
frame of the simulator's skin, and the /local_nav runtime on the frames of /tactile.
"""

from __future__ import annotations

import numpy as np


class LinkForces:
    """(positions (T, 3), forces (T,)) of the taxels -> (n_links, 3) resultant contact force per
    link, for one taxel layout (``ring``, ``link``: (T,) ids of each taxel's ring and link)."""

    def __init__(self, ring: np.ndarray, link: np.ndarray, n_links: int | None = None):
        self.ring, self.link = np.asarray(ring, np.int64), np.asarray(link, np.int64)
        if self.ring.shape != self.link.shape or self.ring.ndim != 1:
            raise ValueError(f"link forces: ring and link must be (T,) ids alike, got {self.ring.shape}, {self.link.shape}")
        self.n_rings = int(self.ring.max()) + 1 if self.ring.size else 0
        self.n_links = int(self.link.max()) + 1 if n_links is None else int(n_links)
        self.per_ring = np.maximum(np.bincount(self.ring, minlength=self.n_rings), 1)[:, None]

    def __call__(self, positions, forces) -> np.ndarray:
        p = np.asarray(positions, float).reshape(-1, 3)
        f = np.asarray(forces, float).reshape(-1)
        if len(p) != self.ring.size or len(f) != self.ring.size:
            raise ValueError(f"link forces: expected {self.ring.size} taxels, got {len(p)} positions and {len(f)} forces")
        centre = np.zeros((self.n_rings, 3))
        np.add.at(centre, self.ring, p)
        inward = centre[self.ring] / self.per_ring[self.ring] - p
        inward /= np.maximum(np.linalg.norm(inward, axis=1, keepdims=True), 1e-9)
        out = np.zeros((self.n_links, 3))
        np.add.at(out, self.link, np.nan_to_num(f)[:, None] * inward)
        return out


def tilt_deg(force) -> np.ndarray:
    """Degrees from the vertical of resultant forces (..., 3); 0 where there is no force."""
    f = np.asarray(force, float)
    horizontal, vertical = np.linalg.norm(f[..., :2], axis=-1), np.maximum(f[..., 2], 0.0)
    return np.degrees(np.arctan2(horizontal, np.where((horizontal == 0) & (vertical == 0), 1.0, vertical)))
