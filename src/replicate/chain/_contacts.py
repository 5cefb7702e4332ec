"""The nodes' unilateral contacts with the floor and the discs: candidates, projectors, review.

A node in contact has its velocity fixed along each active contact normal; its generalized
inverse mass is then the projector W_i = minv_i (I - n n^T) (zero with two normals), so that the
link impulses always solve one symmetric tridiagonal system (:mod:`._linalg`).  The contacts of
the discs with the links' interiors are in :mod:`._link_contacts`.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ._linalg import set_projector, velocity

CONTACT_TOL = 1e-10  # (x the impulse scale) a contact is released or engaged only beyond this
PARALLEL_TOL = 1e-12  # two contact normals closer than this in angle are one direction


@njit(cache=True)
def gather(ccount, cn1, cn2, ct1, ct2, on1, on2, ncount, n1, n2, t1, t2):
    """The active contact normals of each node (``ncount``, n1, n2, t1, t2 of :class:`._data.Nodes`),
    from its candidates and their flags (:class:`._data.Contacts`)."""
    for i in range(ccount.size):
        k = 0
        if ccount[i] >= 1 and on1[i]:
            n1[i, 0], n1[i, 1], t1[i] = cn1[i, 0], cn1[i, 1], ct1[i]
            k = 1
        if ccount[i] >= 2 and on2[i]:
            if k == 0:
                n1[i, 0], n1[i, 1], t1[i] = cn2[i, 0], cn2[i, 1], ct2[i]
            else:
                n2[i, 0], n2[i, 1], t2[i] = cn2[i, 0], cn2[i, 1], ct2[i]
            k += 1
        ncount[i] = k


@njit(cache=True)
def node_operators(minv, vstar, ncount, n1, n2, t1, t2, W, base):
    """W_i and the base velocity b_i (the velocity with the contact targets met, before links)."""
    for i in range(minv.size):
        c = ncount[i] if minv[i] > 0.0 else 0
        set_projector(W, i, minv[i], c, n1[i, 0], n1[i, 1])
        if c == 0:
            base[i, 0] = vstar[i, 0]
            base[i, 1] = vstar[i, 1]
        elif c == 1:
            s = n1[i, 0] * vstar[i, 0] + n1[i, 1] * vstar[i, 1] - t1[i]
            base[i, 0] = vstar[i, 0] - n1[i, 0] * s
            base[i, 1] = vstar[i, 1] - n1[i, 1] * s
        else:
            det = n1[i, 0] * n2[i, 1] - n1[i, 1] * n2[i, 0]
            if abs(det) < PARALLEL_TOL:  # squeezed between opposite surfaces: meet the first, stop along it
                s = n1[i, 0] * vstar[i, 0] + n1[i, 1] * vstar[i, 1] - t1[i]
                base[i, 0] = vstar[i, 0] - n1[i, 0] * s
                base[i, 1] = vstar[i, 1] - n1[i, 1] * s
            else:
                base[i, 0] = (t1[i] * n2[i, 1] - t2[i] * n1[i, 1]) / det
                base[i, 1] = (n1[i, 0] * t2[i] - n2[i, 0] * t1[i]) / det


@njit(cache=True)
def contact_candidates(x, v, vstar, minv, has_floor, floor_y, restitution, obs_r, obs_c, obs_on, obs_v,
                       ccount, cn1, cn2, ct1, ct2, ckind1, ckind2, step, dt, ltol):
    """The contacts predicted to touch within the step (:class:`._data.Contacts`), at most two per
    node, with their normals and target normal velocities (floor: land exactly, or Newton's
    v+ = -e v-; a disc: follow its surface)."""
    for i in range(x.shape[0]):
        ccount[i] = 0
        if minv[i] == 0.0:
            continue
        if has_floor:
            gap = x[i, 1] - floor_y
            if gap + dt * vstar[i, 1] <= ltol:
                # inelastic: land exactly on the floor; elastic: Newton's law v+ = -e v-
                tg = -restitution * min(v[i, 1], 0.0)
                if restitution == 0.0:
                    tg = -gap / dt if gap > ltol else 0.0
                cn1[i, 0], cn1[i, 1], ct1[i], ckind1[i] = 0.0, 1.0, tg, -1
                ccount[i] = 1
        for j in range(obs_r.size):
            if not (obs_on[j, step] and obs_on[j, step + 1]) or ccount[i] >= 2:
                continue
            dx = x[i, 0] - obs_c[j, step, 0]
            dy = x[i, 1] - obs_c[j, step, 1]
            rr = np.sqrt(dx * dx + dy * dy)
            if rr == 0.0:
                continue
            nx, ny = dx / rr, dy / rr
            gap = rr - obs_r[j]
            vn = nx * (vstar[i, 0] - obs_v[j, 0]) + ny * (vstar[i, 1] - obs_v[j, 1])
            if gap + dt * vn > ltol:
                continue
            tg = nx * obs_v[j, 0] + ny * obs_v[j, 1] - max(gap, 0.0) / dt
            if ccount[i] == 0:
                cn1[i, 0], cn1[i, 1], ct1[i], ckind1[i] = nx, ny, tg, j
                ccount[i] = 1
            elif abs(cn1[i, 0] * ny - cn1[i, 1] * nx) < PARALLEL_TOL and cn1[i, 0] * nx + cn1[i, 1] * ny > 0:
                # the same direction as the first contact: keep the stricter of the two
                if tg > ct1[i]:
                    cn1[i, 0], cn1[i, 1], ct1[i], ckind1[i] = nx, ny, tg, j
            else:
                cn2[i, 0], cn2[i, 1], ct2[i], ckind2[i] = nx, ny, tg, j
                ccount[i] = 2


@njit(cache=True)
def contact_impulses(W, base, f, minv, vstar, ncount, n1, n2, i):
    """Impulses p1, p2 along the active normals of node i: b - u = minv (p1 n1 + p2 n2).

    (W is not read: with it first, LLVM inlines this into review_contacts' loop over the nodes;
    without it, it stays a call a node, a third of a step on a floor.  Measured, keep it.)"""
    ux = vstar[i, 0] + minv[i] * f[i, 0]
    uy = vstar[i, 1] + minv[i] * f[i, 1]
    bx = (base[i, 0] - ux) / minv[i]
    by = (base[i, 1] - uy) / minv[i]
    if ncount[i] == 1:
        return bx * n1[i, 0] + by * n1[i, 1], 0.0
    det = n1[i, 0] * n2[i, 1] - n1[i, 1] * n2[i, 0]
    if abs(det) < PARALLEL_TOL:
        return bx * n1[i, 0] + by * n1[i, 1], 0.0
    return (bx * n2[i, 1] - by * n2[i, 0]) / det, (n1[i, 0] * by - n1[i, 1] * bx) / det


@njit(cache=True)
def review_contacts(minv, ccount, cn1, cn2, ct1, ct2, on1, on2, W, base, f, vstar, ncount, n1, n2, e, active,
                    target, degen, scale):
    """One pass of the contact active set: release a contact that pulls, engage one that would be
    penetrated, and release the contacts that clamp a link they would stretch.  Returns whether
    anything changed."""
    changed = False
    for k in range(e.shape[0]):  # a link held at both ends by contacts it would stretch
        if active[k] and degen[k]:
            ext = e[k, 0] * (base[k + 1, 0] - base[k, 0]) + e[k, 1] * (base[k + 1, 1] - base[k, 1])
            if ext > target[k] + 1e-12:
                for i in (k, k + 1):
                    if minv[i] > 0.0 and (on1[i] or on2[i]):
                        on1[i] = False
                        on2[i] = False
                        changed = True
    ptol = CONTACT_TOL * scale
    for i in range(minv.size):
        if ccount[i] == 0:
            continue
        if ncount[i] == 0:  # released: engage a candidate that would be penetrated
            ux = vstar[i, 0] + minv[i] * f[i, 0]
            uy = vstar[i, 1] + minv[i] * f[i, 1]
            if ct1[i] - (cn1[i, 0] * ux + cn1[i, 1] * uy) > ptol * minv[i]:
                on1[i] = True
                changed = True
            if ccount[i] >= 2 and ct2[i] - (cn2[i, 0] * ux + cn2[i, 1] * uy) > ptol * minv[i]:
                on2[i] = True
                changed = True
            continue
        p1, p2 = contact_impulses(W, base, f, minv, vstar, ncount, n1, n2, i)
        first_is_1 = on1[i]  # which candidate is the first active normal
        if p1 < -ptol:
            if first_is_1:
                on1[i] = False
            else:
                on2[i] = False
            changed = True
        if ncount[i] == 2 and p2 < -ptol:
            on2[i] = False
            changed = True
        if ncount[i] == 1 and ccount[i] == 2:  # the other candidate penetrated?
            vx, vy = velocity(W, base, f, i)
            if first_is_1 and ct2[i] - (cn2[i, 0] * vx + cn2[i, 1] * vy) > ptol * minv[i]:
                on2[i] = True
                changed = True
            elif not first_is_1 and ct1[i] - (cn1[i, 0] * vx + cn1[i, 1] * vy) > ptol * minv[i]:
                on1[i] = True
                changed = True
    return changed
