"""Whole-body tactile skin: taxel layout and normal-pressure readings from MuJoCo contacts.

Layout. ``n_taxels`` taxels sit in rings of ``taxels_per_ring`` around the body. Ring k goes to
the link under arc length s_k = (k + 1/2) * length / n_rings from the head tip, so rings are
spread evenly over the whole 1.7 m body (for 207 taxels: 23 rings, two on every link but
link_6, which has one), and a link's rings are evenly spaced along it. Taxel ids run head to
tail, ring by ring; inside a ring the angle grows from the link's +y axis towards +z
(angle = 2*pi*a / n_in_ring). ``TaxelLayout.table()`` gives the id -> (link, ring, angle)
table that README documents. Link frames: x toward the head, z up when the chain is straight.

Readings (no extra collision geoms: paper Table 3 shows where 200 sensor geoms lead).
For every contact that touches a link shell we take the contact's normal force from the
constraint solver (pyramidal cone: the normal part of each facet force is the facet force
itself, so f_n = sum of the facet forces). The contact point lies on the shell, and f_n is
spread over the taxels of that link with Gaussian weights of the distance d_k between the
point and taxel k, w_k ~ exp(-d_k^2 / (2 sigma^2)), normalised so that sum_k w_k = 1: the
force is conserved. Around a ring d_k is the chord, within 1 % of the arc r * dalpha for
the neighbouring taxels that carry the weight. A taxel's reading is the sum of the forces
given to it (N).

Cost is paid only when ``read`` is called (at the tactile rate), never per physics step; the
loop over contacts runs compiled (cobra_sim.kernels.spread_contacts, ~6 us a read).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from cobra_sim.kernels import spread_contacts
from cobra_sim.params import RobotParams


@dataclass(frozen=True)
class TaxelLayout:
    link: np.ndarray      # (T,) int, link index 0 (head) .. n_links-1 (tail)
    ring: np.ndarray      # (T,) int, global ring index, head to tail
    angle: np.ndarray     # (T,) rad, about the link's x axis from +y toward +z
    axial: np.ndarray     # (T,) m, along the link's x axis from the link centre
    radius: float
    taxels_per_ring: int

    @property
    def n_taxels(self) -> int:
        return int(self.link.size)

    @staticmethod
    def build(n_taxels: int, taxels_per_ring: int, n_links: int, length: float,
              radius: float) -> "TaxelLayout":
        n_rings = -(-n_taxels // taxels_per_ring) if n_taxels else 0
        link_len = length / n_links
        # Taxel counts per ring as even as possible (207 = 23 rings of 9).
        counts = np.diff(np.linspace(0, n_taxels, n_rings + 1).round().astype(int))
        # Ring k belongs to the link under arc length s_k; inside its link the rings are then
        # spread evenly (a link with m rings has them at L/2 - (j + 1/2) L / m), so no ring
        # sits on a joint.
        s = (np.arange(n_rings) + 0.5) * length / max(n_rings, 1)
        ring_link = np.minimum((s // link_len).astype(int), n_links - 1)
        per_link = np.bincount(ring_link, minlength=n_links)
        first = np.concatenate([[0], np.cumsum(per_link)[:-1]])[ring_link]
        j = np.arange(n_rings) - first
        ring_axial = link_len / 2 - (j + 0.5) * link_len / per_link[ring_link]
        ring = np.repeat(np.arange(n_rings), counts)
        within = np.concatenate([np.arange(c) for c in counts]) if n_rings else np.zeros(0, int)
        angle = 2 * np.pi * within / np.repeat(counts, counts) if n_rings else np.zeros(0)
        return TaxelLayout(link=ring_link[ring], ring=ring, angle=angle, axial=ring_axial[ring],
                           radius=radius, taxels_per_ring=taxels_per_ring)

    @staticmethod
    def from_params(params: RobotParams) -> "TaxelLayout":
        t, r = params.tactile, params.robot
        return TaxelLayout.build(t["n_taxels"], t["taxels_per_ring"], r["n_links"], r["length"],
                                 r["link_radius"])

    def table(self) -> list[tuple[int, int, int, float]]:
        """(taxel id, link, ring, angle in rad) for every taxel."""
        return [(k, int(self.link[k]), int(self.ring[k]), float(self.angle[k]))
                for k in range(self.n_taxels)]

    def local_positions(self) -> np.ndarray:
        """(T, 3) taxel positions on the shell, in their link frames."""
        return np.stack([self.axial, self.radius * np.cos(self.angle),
                         self.radius * np.sin(self.angle)], axis=1)


class TactileSkin:
    """Turns the contacts of one MjData into taxel forces (N), on demand."""

    def __init__(self, model: mujoco.MjModel, link_geom_ids: np.ndarray,
                 link_body_ids: np.ndarray, layout: TaxelLayout, sigma: float):
        self.layout = layout
        self.sigma = sigma
        self.link_body_ids = np.ascontiguousarray(link_body_ids, dtype=np.int64)
        # geom id -> link index (-1 for geoms that are not a link shell)
        self.geom_link = np.full(model.ngeom, -1, np.int64)
        self.geom_link[link_geom_ids] = np.arange(len(link_geom_ids))
        # Per link, its taxel ids and their positions in the link frame, padded to a rectangle.
        n_links = len(link_geom_ids)
        per_link = [np.flatnonzero(layout.link == i) for i in range(n_links)]
        width = max([len(p) for p in per_link] + [1])
        self.link_taxels = np.zeros((n_links, width), np.int64)
        self.taxels_in_link = np.array([len(p) for p in per_link], np.int64)
        self.taxel_local = np.zeros((n_links, width, 3))
        local = layout.local_positions()
        for i, ids in enumerate(per_link):
            self.link_taxels[i, :len(ids)] = ids
            self.taxel_local[i, :len(ids)] = local[ids]
        self._local = local
        self._taxel_body = self.link_body_ids[layout.link]
        self._neg_inv_2s2 = -1.0 / (2.0 * sigma ** 2)
        self._pyramidal = model.opt.cone == mujoco.mjtCone.mjCONE_PYRAMIDAL
        self._out = np.zeros(layout.n_taxels)

    def contact_normal_forces(self, data: mujoco.MjData) -> np.ndarray:
        """(ncon,) normal force of each contact (N), from the constraint solver's efc_force.

        The per-contact reference the tests check against mj_contactForce; read() does the
        same inside its compiled kernel."""
        ncon = data.ncon
        contact = data.contact
        adr, dim = contact.efc_address[:ncon], contact.dim[:ncon]
        rows = np.where(dim > 1, 2 * (dim - 1), 1) if self._pyramidal else np.ones_like(dim)
        forces = np.array([data.efc_force[a:a + r].sum() if a >= 0 else 0.0
                           for a, r in zip(adr, rows)])
        return forces

    def read(self, data: mujoco.MjData) -> np.ndarray:
        """(T,) taxel normal forces (N) for the current state of ``data``."""
        if self.layout.n_taxels == 0:
            return np.zeros(0)
        contact = data.contact
        spread_contacts(data.ncon, contact.geom, contact.pos, contact.dim, contact.efc_address,
                        data.efc_force, self._pyramidal, data.xpos, data.xmat, self.link_body_ids,
                        self.geom_link, self.link_taxels, self.taxels_in_link, self.taxel_local,
                        self._neg_inv_2s2, self._out)
        return self._out.copy()

    def positions(self, data: mujoco.MjData) -> np.ndarray:
        """(T, 3) world positions of the taxels, in taxel-id order."""
        rot = data.xmat[self._taxel_body].reshape(-1, 3, 3)
        return data.xpos[self._taxel_body] + np.einsum("nij,nj->ni", rot, self._local)
