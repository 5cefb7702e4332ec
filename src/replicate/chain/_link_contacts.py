"""The discs' contacts with the links' interiors (``contact="links"``).

A disc touching link k at the fraction s of it pushes along the outward normal n at that point,
(1 - s) of the impulse on node k and s on node k+1.  Its impulse is solved on top of the link
system by a Schur complement (:func:`settle_link_contacts`), one more tridiagonal solve a contact.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ._contacts import CONTACT_TOL
from ._linalg import DEGENERATE_TOL, link_forces, solve_dense, thomas, velocity

EDGE = 1e-3  # (x the link) a disc touching a link this near one of its ends touches that node instead


@njit(cache=True)
def link_contact_candidates(x, vstar, minv, obs_r, obs_c, obs_on, obs_v, disc_links, capacity, lk, ls, ln, lt,
                            step, dt, ltol):
    """The links that a disc is predicted to touch within the step in their interior (the closest
    point at a fraction s of the link, EDGE < s < 1 - EDGE; nearer an end, the node is the
    contact), with the outward normal there and the target normal velocity of the point
    (1 - s) v_k + s v_k+1: the disc's, less gap/dt, so that the link lands on the disc or is pushed
    back out of it within the step.  Returns their number, or -1 - j if disc j touches more links
    than its capacity (``model.disc_capacity``)."""
    m = 0
    for j in range(obs_r.size):
        if not disc_links[j] or not (obs_on[j, step] and obs_on[j, step + 1]):
            continue
        cx, cy, r = obs_c[j, step, 0], obs_c[j, step, 1], obs_r[j]
        found = 0
        for k in range(x.shape[0] - 1):
            if minv[k] == 0.0 and minv[k + 1] == 0.0:
                continue
            dx, dy = x[k + 1, 0] - x[k, 0], x[k + 1, 1] - x[k, 1]
            d2 = dx * dx + dy * dy
            if d2 == 0.0:
                continue
            s = ((cx - x[k, 0]) * dx + (cy - x[k, 1]) * dy) / d2
            if s <= EDGE or s >= 1.0 - EDGE:
                continue
            qx, qy = x[k, 0] + s * dx - cx, x[k, 1] + s * dy - cy
            rr = np.sqrt(qx * qx + qy * qy)
            if rr == 0.0:
                continue
            nx, ny = qx / rr, qy / rr
            gap = rr - r
            vn = (nx * ((1.0 - s) * vstar[k, 0] + s * vstar[k + 1, 0] - obs_v[j, 0])
                  + ny * ((1.0 - s) * vstar[k, 1] + s * vstar[k + 1, 1] - obs_v[j, 1]))
            if gap + dt * vn > ltol:
                continue
            if found == capacity[j]:
                return -1 - j
            lk[m], ls[m], ln[m, 0], ln[m, 1] = k, s, nx, ny
            lt[m] = nx * obs_v[j, 0] + ny * obs_v[j, 1] - gap / dt
            m += 1
            found += 1
    return m


@njit(cache=True)
def _share(k, s, i):
    """The share of node i in a unit impulse on link k at fraction s: 1 - s, s, or 0."""
    return 1.0 - s if i == k else (s if i == k + 1 else 0.0)


@njit(cache=True)
def _response_at(W, e, y, normal, share, i, n):
    """Velocity change of node i from a unit link contact (``share`` of its impulse along
    ``normal`` on node i) and the links' response y: W_i (g_i + y_i e_i - y_i-1 e_i-1)."""
    fx, fy = share * normal[0], share * normal[1]
    if i < n:
        fx += y[i] * e[i, 0]
        fy += y[i] * e[i, 1]
    if i > 0:
        fx -= y[i - 1] * e[i - 1, 0]
        fy -= y[i - 1] * e[i - 1, 1]
    return W[i, 0] * fx + W[i, 1] * fy, W[i, 1] * fx + W[i, 2] * fy


@njit(cache=True)
def settle_link_contacts(lk, ls, ln, lt, Y, S, b, p, on, idx, rhs, u, e, active, lam, W, base, f, lower, diag, upper,
                         cp, dp, degen, m, scale):
    """The impulses p >= 0 of the ``m`` link contacts, once the link impulses lam and the net link
    impulses f are known without them.  A unit impulse on contact j (n_j (1 - s_j) on node k_j,
    n_j s_j on node k_j + 1) changes the link impulses by y_j = A^-1 D W g_j (one more tridiagonal
    solve on the same operator A); the contacts' normal velocities then change by S p, with
    S_ij = G_i W (g_j - D^T y_j), and the active contacts meet their targets: S_AA p_A = t_A - G_A u,
    an active set over the contacts (release one that pulls, engage one that would be penetrated).
    Then lam += Y p and f += the contacts' and the links' impulses.  Returns the iterations taken,
    or -1 if the set did not settle or S was singular."""
    n = e.shape[0]
    for j in range(m):  # the links' response to a unit impulse on each contact
        k, s = lk[j], ls[j]
        gx0, gy0 = (1.0 - s) * ln[j, 0], (1.0 - s) * ln[j, 1]
        gx1, gy1 = s * ln[j, 0], s * ln[j, 1]
        wx0, wy0 = W[k, 0] * gx0 + W[k, 1] * gy0, W[k, 1] * gx0 + W[k, 2] * gy0
        wx1, wy1 = W[k + 1, 0] * gx1 + W[k + 1, 1] * gy1, W[k + 1, 1] * gx1 + W[k + 1, 2] * gy1
        rhs[:] = 0.0
        if k > 0 and active[k - 1] and not degen[k - 1]:  # link k-1 ends at node k
            rhs[k - 1] = e[k - 1, 0] * wx0 + e[k - 1, 1] * wy0
        if active[k] and not degen[k]:
            rhs[k] = e[k, 0] * (wx1 - wx0) + e[k, 1] * (wy1 - wy0)
        if k + 1 < n and active[k + 1] and not degen[k + 1]:  # link k+1 starts at node k+1
            rhs[k + 1] = -(e[k + 1, 0] * wx1 + e[k + 1, 1] * wy1)
        thomas(lower, diag, upper, rhs, Y[j], cp, dp)
    for i in range(m):  # S and the normal velocities without the contacts
        ki, si = lk[i], ls[i]
        u0x0, u0y0 = velocity(W, base, f, ki)
        u0x1, u0y1 = velocity(W, base, f, ki + 1)
        u[i] = ln[i, 0] * ((1.0 - si) * u0x0 + si * u0x1) + ln[i, 1] * ((1.0 - si) * u0y0 + si * u0y1)
        for j in range(m):
            ax, ay = _response_at(W, e, Y[j], ln[j], _share(lk[j], ls[j], ki), ki, n)
            bx, by = _response_at(W, e, Y[j], ln[j], _share(lk[j], ls[j], ki + 1), ki + 1, n)
            S[i, j] = ln[i, 0] * ((1.0 - si) * ax + si * bx) + ln[i, 1] * ((1.0 - si) * ay + si * by)
        b[i] = lt[i] - u[i]
        # a link immobile along the normal (both ends held) cannot be pushed: not a contact
        on[i] = S[i, i] > DEGENERATE_TOL * (W[ki, 0] + W[ki, 2] + W[ki + 1, 0] + W[ki + 1, 2]) + 1e-300
    ptol = CONTACT_TOL * scale
    for it in range(4 * m + 10):
        na = 0
        for j in range(m):
            p[j] = 0.0
            if on[j]:
                idx[na] = j
                na += 1
        if na > 0 and not solve_dense(S, b, idx, na, p):
            return -1
        changed = False
        worst, wj = -ptol, -1
        for j in range(m):  # release the contact that pulls most
            if on[j] and p[j] < worst:
                worst, wj = p[j], j
        if wj >= 0:
            on[wj] = False
            changed = True
        else:
            for i in range(m):  # engage a contact that would be penetrated
                if not on[i] and S[i, i] > 0.0:
                    vn = u[i]
                    for j in range(m):
                        vn += S[i, j] * p[j]
                    if lt[i] - vn > ptol * S[i, i]:
                        on[i] = True
                        changed = True
        if not changed:
            for j in range(m):
                if p[j] != 0.0:
                    for q in range(n):
                        lam[q] += p[j] * Y[j, q]
            link_forces(e, lam, f)
            for j in range(m):
                if p[j] != 0.0:
                    k, s = lk[j], ls[j]
                    f[k, 0] += p[j] * (1.0 - s) * ln[j, 0]
                    f[k, 1] += p[j] * (1.0 - s) * ln[j, 1]
                    f[k + 1, 0] += p[j] * s * ln[j, 0]
                    f[k + 1, 1] += p[j] * s * ln[j, 1]
            return it + 1
    return -1
