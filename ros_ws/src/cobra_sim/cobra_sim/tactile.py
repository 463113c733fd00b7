"""Whole-body tactile skin: taxel layout and normal-pressure readings from MuJoCo contacts.

Layout. ``n_taxels`` taxels sit in rings of ``taxels_per_ring`` around the body. Ring k is at
arc length s_k = (k + 1/2) * length / n_rings from the head tip, so rings are evenly spaced
along the whole 1.7 m body and each link carries one or two of them. Taxel ids run head to
tail, ring by ring; inside a ring the angle grows from the link's +y axis towards +z
(angle = 2*pi*a / n_in_ring). ``TaxelLayout.table()`` gives the id -> (link, ring, angle)
table that README documents. Link frames: x toward the head, z up when the chain is straight.

Readings (no extra collision geoms: paper Table 3 shows where 200 sensor geoms lead).
For every contact that touches a link shell we take the contact's normal force from the
constraint solver (pyramidal cone: the normal part of each facet force is the facet force
itself, so f_n = sum of the facet forces). The contact point, expressed in that link's frame
as (axial u, angle alpha), spreads f_n over the link's taxels with Gaussian weights
w_k ~ exp(-(du^2 + (r * dalpha)^2) / (2 sigma^2)), normalised so that sum_k w_k = 1: the
force is conserved. A taxel's reading is the sum of the forces given to it (N).

Cost is paid only when ``read`` is called (at the tactile rate), never per physics step.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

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
        s = (np.arange(n_rings) + 0.5) * length / max(n_rings, 1)
        ring_link = np.minimum((s // link_len).astype(int), n_links - 1)
        ring_axial = link_len / 2 - (s - ring_link * link_len)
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
        self.link_body_ids = np.asarray(link_body_ids)
        # geom id -> link index (-1 for geoms that are not a link shell)
        self.geom_link = np.full(model.ngeom, -1, int)
        self.geom_link[link_geom_ids] = np.arange(len(link_geom_ids))
        # Per link, the ids of its taxels, padded with -1 to a rectangle (links x width).
        n_links = len(link_geom_ids)
        per_link = [np.flatnonzero(layout.link == i) for i in range(n_links)]
        width = max([len(p) for p in per_link] + [1])
        self.link_taxels = np.full((n_links, width), -1, int)
        for i, ids in enumerate(per_link):
            self.link_taxels[i, :len(ids)] = ids
        valid = self.link_taxels >= 0
        self._local = layout.local_positions()
        safe = np.where(valid, self.link_taxels, 0)
        local = self._local[safe] if layout.n_taxels else np.zeros(valid.shape + (3,))
        tax_local = np.where(valid[..., None], local, 1e3)   # (links, width, 3)
        self._tax_local_t = np.ascontiguousarray(tax_local.transpose(0, 2, 1))
        # Where taxel k sits in the flattened (links x width) table.
        self._flat_index = np.empty(layout.n_taxels, int)
        self._flat_index[self.link_taxels[valid]] = np.flatnonzero(valid.ravel())
        # Padding slots point at an extra bin that read() drops.
        self._nbins = layout.n_taxels + 1
        self.link_taxels = np.where(valid, self.link_taxels, layout.n_taxels)
        self._neg_inv_2s2 = -1.0 / (2.0 * sigma ** 2)
        # Rows of efc_force per contact: pyramidal cones have 2(condim-1) facets (1 if
        # frictionless), elliptic ones carry the normal force in their first row.
        pyramidal = model.opt.cone == mujoco.mjtCone.mjCONE_PYRAMIDAL
        self._rows_for_dim = (lambda dim: np.where(dim > 1, 2 * (dim - 1), 1)) if pyramidal \
            else (lambda dim: np.ones_like(dim))
        self._row_offsets = np.arange(10)          # condim <= 6: at most 10 facets
        condims = np.unique(model.geom_condim)
        # Contact dim is the larger condim of its two geoms: constant if all geoms agree.
        self._fixed_rows = int(self._rows_for_dim(condims)[0]) if condims.size == 1 else None

    def contact_normal_forces(self, data: mujoco.MjData) -> np.ndarray:
        """(ncon,) normal force of each contact (N), from the constraint solver's efc_force."""
        ncon = data.ncon
        if ncon == 0:
            return np.zeros(0)
        return self._normal_forces(data, data.contact, np.arange(ncon))

    def _normal_forces(self, data: mujoco.MjData, contact, con: np.ndarray) -> np.ndarray:
        adr = contact.efc_address[con]
        if self._fixed_rows is not None:
            forces = data.efc_force[adr[:, None] + self._row_offsets[:self._fixed_rows]].sum(axis=1)
        else:
            n_rows = self._rows_for_dim(contact.dim[con])
            used = self._row_offsets[:int(n_rows.max())] < n_rows[:, None]
            rows = np.where(used, adr[:, None] + self._row_offsets[:used.shape[1]], 0)
            forces = np.where(used, data.efc_force[rows], 0.0).sum(axis=1)
        if adr.min() < 0:       # -1: a contact inside the margin that the solver left out
            forces[adr < 0] = 0.0
        return forces

    def read(self, data: mujoco.MjData) -> np.ndarray:
        """(T,) taxel normal forces (N) for the current state of ``data``."""
        ncon = data.ncon
        if ncon == 0 or self.layout.n_taxels == 0:
            return np.zeros(self.layout.n_taxels)
        contact = data.contact
        sides = self.geom_link[contact.geom[:ncon]].ravel()   # link of each contact side, or -1
        pick = (sides >= 0).nonzero()[0]                       # every (contact, shell side) pair
        if pick.size == 0:
            return np.zeros(self.layout.n_taxels)
        link, con = sides[pick], pick >> 1
        fn = self._normal_forces(data, contact, con)
        # The contact point lies on the shell (to within the penetration, ~1 mm), so the
        # distance to a taxel is measured straight in the world frame. Padding slots sit
        # 1 km away and get zero weight; every real contact is within ~17 cm of a taxel of
        # its link, so the weights never all underflow.
        diff = contact.pos[con][:, :, None] - self._padded_positions(data)[link]   # (n, 3, width)
        diff *= diff
        w = np.exp(diff.sum(axis=1) * self._neg_inv_2s2)                 # (n, width)
        w *= (fn / w.sum(axis=1))[:, None]                                # sum_k w_k = f_n
        return np.bincount(self.link_taxels[link].ravel(), weights=w.ravel(),
                           minlength=self._nbins)[:-1]

    def _padded_positions(self, data: mujoco.MjData) -> np.ndarray:
        """(links, 3, width) world positions of each link's taxels (padding slots included)."""
        ids = self.link_body_ids
        return data.xmat[ids].reshape(-1, 3, 3) @ self._tax_local_t + data.xpos[ids][:, :, None]

    def positions(self, data: mujoco.MjData) -> np.ndarray:
        """(T, 3) world positions of the taxels, in taxel-id order."""
        padded = self._padded_positions(data).transpose(0, 2, 1).reshape(-1, 3)
        return padded[self._flat_index]
