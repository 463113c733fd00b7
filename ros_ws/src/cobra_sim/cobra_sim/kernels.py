"""Compiled (numba) kernels for the per-tick hot path of the simulation core.

Why compiled: the work per call is tiny (about 30 contacts, 12 links), so numpy's fixed cost of
~1 us per call dominates. The vectorized numpy version of the tactile read took 31-34 us per
call here, 25 numpy calls deep; this kernel takes ~6 us, which is what keeps the skin under
5 % of the simulation cost (scripts/bench.py sim). The kernels are plain loops over
contacts and taxels, written to be read next to the formulas in tactile.py and core.py.
``cache=True`` keeps the compiled code on disk, so only the first process pays the ~0.5 s.
"""

from __future__ import annotations

import math

import numba
import numpy as np


@numba.njit(cache=True, nogil=True)
def spread_contacts(ncon, geom, pos, dim, efc_address, efc_force, pyramidal, xpos, xmat, link_body,
                    geom_link, link_taxels, taxels_in_link, taxel_local, neg_inv_2s2, out):
    """Taxel normal forces from the contacts (see tactile.py for the model).

    For each contact c with a link shell on either side:
        f_n = sum of its 2 (dim - 1) pyramid facet forces (the normal part of each is itself);
              an elliptic cone (or dim 1) keeps f_n in its first row
        p_k = xpos_link + R_link @ taxel_local_k                      (taxel k of that link, world)
        w_k = exp(-|pos_c - p_k|^2 / (2 sigma^2)),  out_k += f_n w_k / sum_j w_j
    """
    out[:] = 0.0
    weights = np.empty(link_taxels.shape[1])
    for c in range(ncon):
        adr = efc_address[c]
        if adr < 0:                      # inside the margin but left out by the solver
            continue
        rows = 2 * (dim[c] - 1) if (pyramidal and dim[c] > 1) else 1
        fn = 0.0
        for r in range(rows):
            fn += efc_force[adr + r]
        if fn <= 0.0:
            continue
        for side in range(2):
            link = geom_link[geom[c, side]]
            if link < 0 or taxels_in_link[link] == 0:
                continue
            b = link_body[link]
            total = 0.0
            for k in range(taxels_in_link[link]):
                lx, ly, lz = taxel_local[link, k, 0], taxel_local[link, k, 1], taxel_local[link, k, 2]
                dx = pos[c, 0] - (xpos[b, 0] + xmat[b, 0] * lx + xmat[b, 1] * ly + xmat[b, 2] * lz)
                dy = pos[c, 1] - (xpos[b, 1] + xmat[b, 3] * lx + xmat[b, 4] * ly + xmat[b, 5] * lz)
                dz = pos[c, 2] - (xpos[b, 2] + xmat[b, 6] * lx + xmat[b, 7] * ly + xmat[b, 8] * lz)
                weights[k] = math.exp((dx * dx + dy * dy + dz * dz) * neg_inv_2s2)
                total += weights[k]
            if total <= 1e-300:          # cannot happen on the shell (README, tactile skin)
                continue
            scale = fn / total
            for k in range(taxels_in_link[link]):
                out[link_taxels[link, k]] += weights[k] * scale
    return out


@numba.njit(cache=True, nogil=True)
def body_frame(xipos, link_body, mass, head_minus_tail):
    """(CoM x, y, z, heading) of the robot frame from the link centres of mass (core.py).

    heading = direction of the major axis of the 2x2 horizontal scatter of the link centres,
    0.5 * atan2(2 s_xy, s_xx - s_yy), turned by pi if it points away from the head half.
    """
    n = link_body.shape[0]
    m_tot = cx = cy = cz = 0.0
    mx = my = 0.0
    for i in range(n):
        b = link_body[i]
        m_tot += mass[i]
        cx += mass[i] * xipos[b, 0]
        cy += mass[i] * xipos[b, 1]
        cz += mass[i] * xipos[b, 2]
        mx += xipos[b, 0]
        my += xipos[b, 1]
    mx /= n
    my /= n
    sxx = syy = sxy = hx = hy = 0.0
    for i in range(n):
        b = link_body[i]
        ux, uy = xipos[b, 0] - mx, xipos[b, 1] - my
        sxx += ux * ux
        syy += uy * uy
        sxy += ux * uy
        hx += head_minus_tail[i] * ux
        hy += head_minus_tail[i] * uy
    angle = 0.5 * math.atan2(2.0 * sxy, sxx - syy)
    if math.cos(angle) * hx + math.sin(angle) * hy < 0.0:
        angle = angle + math.pi if angle <= 0.0 else angle - math.pi
    return cx / m_tot, cy / m_tot, cz / m_tot, angle


@numba.njit(cache=True, nogil=True)
def clamp_to_servo(effort, qvel, dof_adr, tau_stall, qd_no_load, ctrl):
    """ctrl = effort clamped to the servo's torque-speed line (core.py); non-finite -> 0.

    Driving (effort and joint velocity of one sign): |tau| <= tau_stall (1 - |qd| / qd_0),
    floored at 0. Braking: |tau| <= tau_stall.
    """
    for j in range(effort.shape[0]):
        e = effort[j] if math.isfinite(effort[j]) else 0.0
        qd = qvel[dof_adr[j]]
        available = tau_stall
        if e * qd > 0.0:
            available = tau_stall * min(max(1.0 - abs(qd) / qd_no_load, 0.0), 1.0)
        ctrl[j] = min(max(e, -available), available)
    return ctrl


@numba.njit(cache=True, nogil=True)
def bad_state_count(warning_number, bad):
    """sum of MjData.warning.number over the indices ``bad`` (the bad-state warnings, core.py)."""
    total = 0
    for k in bad:
        total += warning_number[k]
    return total


@numba.njit(cache=True, nogil=True)
def peak_and_bad_states(qacc, warning_number, bad):
    """(max |qacc|, bad_state_count): the divergence check after every control tick, one call."""
    return max_abs(qacc), bad_state_count(warning_number, bad)


@numba.njit(cache=True, nogil=True)
def max_abs(values):
    """max |v| (NaN if any v is NaN): the divergence check after every control tick."""
    peak = 0.0
    for v in values:
        if v != v:
            return v
        peak = max(peak, abs(v))
    return peak
