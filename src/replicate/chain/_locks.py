"""The lock angle as a unilateral constraint in Moreau-Jean's settle: |phi_i| <= phi_lock.

Joint i (nodes i-1, i, i+1) turns at the rate phi_i' = J_i v, with
J_i = (n_{i-1}/l_{i-1}, -n_{i-1}/l_{i-1} - n_i/l_i, n_i/l_i) on its three nodes (n_k the normal
(-e_y, e_x) of link k, l_k its length).  On the side s = sign(phi_i) it threatens, the constraint
is G v >= h (s phi_i - phi_lock)/dt with G = -s h J_i (h: in units of a velocity): the joint
closes its gap to the lock within the step, or is pushed back to it, and its impulse p >= 0 acts
as G^T p (a moment p h against the turn).

The lock's constraints and the discs' contacts with the links are one set: each is an impulse
pattern on three consecutive nodes (a link contact's is (1 - s) n, s n, 0), solved on top of the
tridiagonal link system by the Schur complement of :func:`settle_constraints`, the general form of
:func:`._link_contacts.settle_link_contacts` (which the chain without a lock keeps, bit for bit).

The candidates are the joints that could reach the lock within the step at the velocities known
before it; a joint that a jerk of the links turns past the lock unforeseen, or that the
projection onto the links and contacts moves past it, is found after the step
(:func:`lock_violations`), and the step is redone from its start with it, aiming inside the lock
by what the projection moved it (at most MAX_REDO times).
"""

from __future__ import annotations

import math

from numba import njit

from ._contacts import CONTACT_TOL
from ._linalg import DEGENERATE_TOL, link_forces, solve_dense, thomas, velocity

REACH = 2.0  # a joint is a candidate if it could reach the lock within REACH times its motion in a step
ANGLE_TOL = 1e-9  # (rad) a joint this close to the lock is at it
REDO_TOL = 1e-7  # (rad) a joint not a candidate that ends a step this far beyond the lock redoes the step
MAX_REDO = 4  # redone steps, at most, before a step stands with a joint beyond the lock


@njit(cache=True)
def link_contacts_as_constraints(lk, ls, ln, lt, ca, cg, ct, m):
    """The first ``m`` constraints: the link contacts, as patterns on nodes k, k+1 (and none on k+2)."""
    for j in range(m):
        s = ls[j]
        ca[j] = lk[j]
        cg[j, 0, 0], cg[j, 0, 1] = (1.0 - s) * ln[j, 0], (1.0 - s) * ln[j, 1]
        cg[j, 1, 0], cg[j, 1, 1] = s * ln[j, 0], s * ln[j, 1]
        cg[j, 2, 0] = cg[j, 2, 1] = 0.0
        ct[j] = lt[j]


@njit(cache=True)
def lock_candidates(x, v, vstar, minv, lock, h, ca, cg, ct, m0, capacity, forced, bias, cand, dt):
    """Append the joints that could reach the lock within the step (their angle's distance to it
    within REACH times their turn in a step, at the last or the free velocities), and the
    ``forced`` ones, to the constraints after the first ``m0``, each aiming ``bias`` inside the
    lock; ``cand`` flags them.  Returns the count, or -1 if more than ``capacity``."""
    n = x.shape[0] - 1
    m = m0
    cand[:] = False
    for i in range(1, n):
        if minv[i - 1] == 0.0 and minv[i] == 0.0 and minv[i + 1] == 0.0:
            continue
        ux, uy = x[i, 0] - x[i - 1, 0], x[i, 1] - x[i - 1, 1]
        wx, wy = x[i + 1, 0] - x[i, 0], x[i + 1, 1] - x[i, 1]
        lu2, lw2 = ux * ux + uy * uy, wx * wx + wy * wy
        if lu2 == 0.0 or lw2 == 0.0:
            continue
        phi = math.atan2(ux * wy - uy * wx, ux * wx + uy * wy)
        ax, ay = -uy / lu2, ux / lu2  # n_{i-1}/l_{i-1}
        cx, cy = -wy / lw2, wx / lw2  # n_i/l_i
        rate_star = (ax * (vstar[i - 1, 0] - vstar[i, 0]) + ay * (vstar[i - 1, 1] - vstar[i, 1])
                     + cx * (vstar[i + 1, 0] - vstar[i, 0]) + cy * (vstar[i + 1, 1] - vstar[i, 1]))
        rate = (ax * (v[i - 1, 0] - v[i, 0]) + ay * (v[i - 1, 1] - v[i, 1])
                + cx * (v[i + 1, 0] - v[i, 0]) + cy * (v[i + 1, 1] - v[i, 1]))
        ahead = phi + dt * rate_star
        s = 1.0 if ahead > 0.0 or (ahead == 0.0 and phi >= 0.0) else -1.0
        gap = lock - s * phi
        if gap > REACH * dt * max(abs(rate_star), abs(rate)) + ANGLE_TOL and not forced[i]:
            continue
        cand[i] = True
        if m == capacity:
            return -1
        ca[m] = i - 1
        sh = s * h  # G in units of a velocity (h phi'), so that p is an impulse as the contacts' are
        cg[m, 0, 0], cg[m, 0, 1] = -sh * ax, -sh * ay
        cg[m, 1, 0], cg[m, 1, 1] = sh * (ax + cx), sh * (ay + cy)
        cg[m, 2, 0], cg[m, 2, 1] = -sh * cx, -sh * cy
        ct[m] = -(gap - bias[i]) * h / dt
        m += 1
    return m


@njit(cache=True)
def lock_violations(x, minv, lock, forced, bias, cand):
    """After a step: the joints that ended it beyond the lock by REDO_TOL, either not candidates
    (a jerk of the links turned them faster than foreseen: ``forced`` now) or candidates moved
    past it by the projection onto the links and the contacts (``bias``: their excess, which the
    redone step aims inside the lock by).  Returns their number: the step is then redone."""
    count = 0
    for i in range(1, x.shape[0] - 1):
        if minv[i - 1] == 0.0 and minv[i] == 0.0 and minv[i + 1] == 0.0:
            continue
        ux, uy = x[i, 0] - x[i - 1, 0], x[i, 1] - x[i - 1, 1]
        wx, wy = x[i + 1, 0] - x[i, 0], x[i + 1, 1] - x[i, 1]
        over = abs(math.atan2(ux * wy - uy * wx, ux * wx + uy * wy)) - lock
        if over > REDO_TOL:
            if cand[i]:
                bias[i] += over
            forced[i] = True
            count += 1
    return count


@njit(cache=True)
def _pattern(cg, j, a, i):
    """Constraint j's impulse pattern (from node a) on node i: 0 off its three nodes."""
    q = i - a
    if 0 <= q < 3:
        return cg[j, q, 0], cg[j, q, 1]
    return 0.0, 0.0


@njit(cache=True)
def _response_at(W, e, y, gx, gy, i, n):
    """Velocity change of node i from a unit impulse of pattern (gx, gy) there and the links'
    response y: W_i (g_i + y_i e_i - y_i-1 e_i-1)."""
    fx, fy = gx, gy
    if i < n:
        fx += y[i] * e[i, 0]
        fy += y[i] * e[i, 1]
    if i > 0:
        fx -= y[i - 1] * e[i - 1, 0]
        fy -= y[i - 1] * e[i - 1, 1]
    return W[i, 0] * fx + W[i, 1] * fy, W[i, 1] * fx + W[i, 2] * fy


@njit(cache=True)
def settle_constraints(ca, cg, ct, Y, S, b, p, on, idx, rhs, u, e, active, lam, W, base, f, lower, diag, upper, cp,
                       dp, degen, m, scale):
    """The impulses p >= 0 of the ``m`` constraints (pattern ``cg`` on nodes ca .. ca + 2, target
    ``ct`` of G v), once the link impulses lam and the net link impulses f are known without them:
    as :func:`._link_contacts.settle_link_contacts`, for any pattern.  Returns the iterations
    taken, or -1 if the set did not settle or S was singular."""
    n = e.shape[0]
    for j in range(m):  # the links' response to a unit impulse on each constraint: y_j = A^-1 D W g_j
        rhs[:] = 0.0
        for q in range(3):
            i = ca[j] + q
            if i > n:
                break
            gx, gy = cg[j, q, 0], cg[j, q, 1]
            wx, wy = W[i, 0] * gx + W[i, 1] * gy, W[i, 1] * gx + W[i, 2] * gy
            if i > 0 and active[i - 1] and not degen[i - 1]:  # node i ends link i-1
                rhs[i - 1] += e[i - 1, 0] * wx + e[i - 1, 1] * wy
            if i < n and active[i] and not degen[i]:  # and starts link i
                rhs[i] -= e[i, 0] * wx + e[i, 1] * wy
        thomas(lower, diag, upper, rhs, Y[j], cp, dp)
    for r in range(m):  # S and the constraints' velocities without them
        a = ca[r]
        u[r] = 0.0
        mob = 0.0
        for j in range(m):
            S[r, j] = 0.0
        for q in range(3):
            i = a + q
            if i > n:
                break
            gx, gy = cg[r, q, 0], cg[r, q, 1]
            vx, vy = velocity(W, base, f, i)
            u[r] += gx * vx + gy * vy
            mob += W[i, 0] + W[i, 2]
            for j in range(m):
                hx, hy = _pattern(cg, j, ca[j], i)
                ax, ay = _response_at(W, e, Y[j], hx, hy, i, n)
                S[r, j] += gx * ax + gy * ay
        b[r] = ct[r] - u[r]
        # a constraint whose nodes are immobile along it cannot be pushed: not engaged
        on[r] = S[r, r] > DEGENERATE_TOL * mob + 1e-300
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
        for j in range(m):  # release the constraint that pulls most
            if on[j] and p[j] < worst:
                worst, wj = p[j], j
        if wj >= 0:
            on[wj] = False
            changed = True
        else:
            for r in range(m):  # engage one that would be violated
                if not on[r] and S[r, r] > 0.0:
                    vn = u[r]
                    for j in range(m):
                        vn += S[r, j] * p[j]
                    if ct[r] - vn > ptol * S[r, r]:
                        on[r] = True
                        changed = True
        if not changed:
            for j in range(m):
                if p[j] != 0.0:
                    for q in range(n):
                        lam[q] += p[j] * Y[j, q]
            link_forces(e, lam, f)
            for j in range(m):
                if p[j] != 0.0:
                    for q in range(3):
                        i = ca[j] + q
                        if i > n:
                            break
                        f[i, 0] += p[j] * cg[j, q, 0]
                        f[i, 1] += p[j] * cg[j, q, 1]
            return it + 1
    return -1
