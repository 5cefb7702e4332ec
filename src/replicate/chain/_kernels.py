"""Compiled kernels of the discrete chain: O(N) per step, no Python in the hot loop.

Nodes i = 0..N carry inverse masses ``minv`` (0 for a pinned or driven node); link k joins nodes
k and k+1 and has rest length ``h``.  Link impulses lam_k >= 0 (tension) act as +lam_k e_k on node
k and -lam_k e_k on node k+1.  A node in contact with the floor or an obstacle has its velocity
fixed along each active contact normal; its generalized inverse mass is then the projector
W_i = minv_i (I - n n^T) (zero with two normals), so the link impulses always solve one
symmetric tridiagonal system, with an active-set iteration over contacts and slack links.  A
disc touching a link in its interior (a link contact) couples the link's two nodes; its impulse is
solved on top of that system by a Schur complement (settle_link_contacts).

Status codes returned by the stepping loops: 0 ok, 1 active set did not settle, 2 position
projection did not converge, 3 non-finite state.
"""

from __future__ import annotations

import numpy as np
from numba import njit

OK, ACTIVE_SET_FAILED, PROJECTION_FAILED, NONFINITE = 0, 1, 2, 3
MAX_ACTIVE_SET = 100  # iterations of the contact/slack-link active set in one step
MAX_PROJECTION = 60  # Newton iterations of the position projection
# named tolerances
LENGTH_TOL = 1e-11  # (x L) a link within this of its length is taut, a contact gap within this is closed
PROJECTION_TOL = 1e-13  # (x L) the positions are projected onto the links to this
TAUT_BAND = 1e-6  # (x L/N) a link shorter than its length by less than this starts a step engaged
RELEASE_TOL = 1e-8  # (x the impulse scale) a link goes slack only under a compression beyond this
CONTACT_TOL = 1e-10  # (x the impulse scale) a contact is released or engaged only beyond this
COMPLIANCE = 1e-10  # relative compliance on the diagonal of the link solve
PARALLEL_TOL = 1e-12  # two contact normals closer than this in angle are one direction
JOIN_TOL = 1e-10  # (x L/N) in the projection, a slack link this close to its length joins
DEGENERATE_TOL = 1e-14  # a link whose ends are immobile along it to this is not solved for
MAX_LINK_CONTACTS = 8  # links one disc may touch in their interior within a step
EDGE = 1e-3  # (x the link) a disc touching a link this near one of its ends touches that node instead


@njit(cache=True)
def thomas(lower, diag, upper, rhs, out, cp, dp):
    """Solve the tridiagonal system (lower[k] x[k-1] + diag[k] x[k] + upper[k] x[k+1] = rhs[k])."""
    n = diag.size
    cp[0] = upper[0] / diag[0]
    dp[0] = rhs[0] / diag[0]
    for k in range(1, n):
        den = diag[k] - lower[k] * cp[k - 1]
        cp[k] = upper[k] / den
        dp[k] = (rhs[k] - lower[k] * dp[k - 1]) / den
    out[n - 1] = dp[n - 1]
    for k in range(n - 2, -1, -1):
        out[k] = dp[k] - cp[k] * out[k + 1]


@njit(cache=True)
def _set_projector(W, i, m, count, nx, ny):
    """W_i = m (I - n n^T) for one contact normal n, m I for none, 0 for two (or m = 0)."""
    if m == 0.0 or count >= 2:
        W[i, 0] = W[i, 1] = W[i, 2] = 0.0
    elif count == 1:
        W[i, 0] = m * (1.0 - nx * nx)
        W[i, 1] = -m * nx * ny
        W[i, 2] = m * (1.0 - ny * ny)
    else:
        W[i, 0] = m
        W[i, 1] = 0.0
        W[i, 2] = m


@njit(cache=True)
def node_operators(minv, vstar, ncount, n1, n2, t1, t2, W, base):
    """W_i and the base velocity b_i (the velocity with the contact targets met, before links)."""
    for i in range(minv.size):
        c = ncount[i] if minv[i] > 0.0 else 0
        _set_projector(W, i, minv[i], c, n1[i, 0], n1[i, 1])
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
def _wdot(W, i, ax, ay, bx, by):
    """a^T W_i b."""
    return ax * (W[i, 0] * bx + W[i, 1] * by) + ay * (W[i, 1] * bx + W[i, 2] * by)


@njit(cache=True)
def _velocity(W, base, f, i):
    """Velocity of node i after the link impulses f: b_i + W_i f_i."""
    return (
        base[i, 0] + W[i, 0] * f[i, 0] + W[i, 1] * f[i, 1],
        base[i, 1] + W[i, 1] * f[i, 0] + W[i, 2] * f[i, 1],
    )


@njit(cache=True)
def assemble(e, W, active, lower, diag, upper, degen):
    """The link operator A (symmetric tridiagonal): A_kk = e_k.(W_k + W_k+1) e_k,
    A_k,k+1 = -e_k.W_k+1 e_k+1; rows of inactive links are the identity."""
    n = e.shape[0]
    for k in range(n):
        degen[k] = False
        if not active[k]:
            lower[k] = 0.0
            upper[k] = 0.0
            diag[k] = 1.0
            continue
        ex, ey = e[k, 0], e[k, 1]
        diag[k] = _wdot(W, k, ex, ey, ex, ey) + _wdot(W, k + 1, ex, ey, ex, ey)
        lower[k] = -_wdot(W, k, ex, ey, e[k - 1, 0], e[k - 1, 1]) if k > 0 and active[k - 1] else 0.0
        upper[k] = -_wdot(W, k + 1, ex, ey, e[k + 1, 0], e[k + 1, 1]) if k < n - 1 and active[k + 1] else 0.0
        if diag[k] <= DEGENERATE_TOL * (W[k, 0] + W[k, 2] + W[k + 1, 0] + W[k + 1, 2]) + 1e-300:
            # both ends immobile along the link (pinned, driven or held by contacts): the link's
            # impulse is not determined here; flag it so the contacts holding it can be reviewed
            diag[k] = 1.0
            lower[k] = 0.0
            upper[k] = 0.0
            degen[k] = True


@njit(cache=True)
def solve_links(e, W, base, active, target, lam, lower, diag, upper, rhs, cp, dp, degen):
    """Link impulses on the active links so that each has extension rate ``target``.

    A relative compliance (COMPLIANCE) on the diagonal keeps the solve defined when a run of
    collinear links is clamped between immobile nodes; the huge impulses it then returns make
    the contacts that clamp it release in the active-set iteration."""
    assemble(e, W, active, lower, diag, upper, degen)
    for k in range(e.shape[0]):
        diag[k] *= 1.0 + COMPLIANCE
    for k in range(e.shape[0]):
        if active[k] and not degen[k]:
            rhs[k] = (
                e[k, 0] * (base[k + 1, 0] - base[k, 0]) + e[k, 1] * (base[k + 1, 1] - base[k, 1]) - target[k]
            )
        else:
            rhs[k] = 0.0
    thomas(lower, diag, upper, rhs, lam, cp, dp)


@njit(cache=True)
def link_forces(e, lam, f):
    """Net link impulse on each node: f_i = lam_i e_i - lam_{i-1} e_{i-1}."""
    f[:, :] = 0.0
    for k in range(e.shape[0]):
        f[k, 0] += lam[k] * e[k, 0]
        f[k, 1] += lam[k] * e[k, 1]
        f[k + 1, 0] -= lam[k] * e[k, 0]
        f[k + 1, 1] -= lam[k] * e[k, 1]


@njit(cache=True)
def unit_links(x, e, length):
    for k in range(e.shape[0]):
        dx = x[k + 1, 0] - x[k, 0]
        dy = x[k + 1, 1] - x[k, 1]
        r = np.sqrt(dx * dx + dy * dy)
        length[k] = r
        if r > 0.0:
            e[k, 0] = dx / r
            e[k, 1] = dy / r
        else:
            e[k, 0] = 0.0
            e[k, 1] = -1.0


@njit(cache=True)
def project_positions(
    x,
    minv,
    h,
    taut_only,
    on_floor,
    floor_y,
    has_floor,
    obs_c,
    obs_r,
    obs_on,
    nobs,
    tol,
    e,
    length,
    W,
    lam,
    lower,
    diag,
    upper,
    rhs,
    cp,
    dp,
    active,
    keep,
    degen,
):
    """Newton projection of the positions onto the links, keeping nodes in contact on their surfaces.

    Rigid links, and string links that were engaged in the step (``keep``), are brought to
    |d| = h; other string links only if they become over-length.  Returns the number of
    iterations, or -1 if the projection did not converge."""
    n = e.shape[0]
    for k in range(n):
        active[k] = keep[k] or not taut_only
    for it in range(MAX_PROJECTION):
        # contact surfaces: clamp, and freeze motion along their normals
        for i in range(minv.size):
            m = minv[i]
            nx = 0.0
            ny = 0.0
            cnt = 0
            if has_floor and (on_floor[i] or x[i, 1] < floor_y):
                if x[i, 1] < floor_y:
                    x[i, 1] = floor_y
                ny = 1.0
                cnt = 1
            for j in range(nobs):
                if obs_on[j]:
                    dx = x[i, 0] - obs_c[j, 0]
                    dy = x[i, 1] - obs_c[j, 1]
                    r = np.sqrt(dx * dx + dy * dy)
                    if r < obs_r[j] * (1.0 + 1e-12) and r > 0.0:
                        x[i, 0] = obs_c[j, 0] + dx / r * obs_r[j]
                        x[i, 1] = obs_c[j, 1] + dy / r * obs_r[j]
                        if cnt == 0:
                            nx, ny = dx / r, dy / r
                        cnt += 1
            _set_projector(W, i, m, cnt, nx, ny)
        unit_links(x, e, length)
        worst = 0.0
        for k in range(n):
            err = length[k] - h
            if taut_only and not active[k]:
                # a slack link joins once taut (within JOIN_TOL of its length: one that is exactly
                # taut must join at once, or a pull would reach one link further per iteration),
                # and then stays for the projection
                active[k] = err > -JOIN_TOL * h
                err = max(err, 0.0)
            else:
                err = abs(err)
            worst = max(worst, err)
        if worst <= tol:
            return it
        # Newton step: shifting node k by +a_k W_k e_k and node k+1 by -a_k W_k+1 e_k changes the
        # link lengths by -A a, so A a = |d| - h
        assemble(e, W, active, lower, diag, upper, degen)
        for k in range(n):
            rhs[k] = length[k] - h if active[k] and not degen[k] else 0.0
        thomas(lower, diag, upper, rhs, lam, cp, dp)
        for k in range(n):
            if not active[k] or degen[k]:
                continue
            ex, ey = e[k, 0], e[k, 1]
            a = lam[k]
            x[k, 0] += a * (W[k, 0] * ex + W[k, 1] * ey)
            x[k, 1] += a * (W[k, 1] * ex + W[k, 2] * ey)
            x[k + 1, 0] -= a * (W[k + 1, 0] * ex + W[k + 1, 1] * ey)
            x[k + 1, 1] -= a * (W[k + 1, 1] * ex + W[k + 1, 2] * ey)
    return -1


@njit(cache=True)
def _gather(ccount, cn1, cn2, ct1, ct2, on1, on2, ncount, n1, n2, t1, t2):
    """The active contact normals of each node, from its candidates and their flags."""
    for i in range(ccount.size):
        c = 0
        if ccount[i] >= 1 and on1[i]:
            n1[i, 0], n1[i, 1], t1[i] = cn1[i, 0], cn1[i, 1], ct1[i]
            c = 1
        if ccount[i] >= 2 and on2[i]:
            if c == 0:
                n1[i, 0], n1[i, 1], t1[i] = cn2[i, 0], cn2[i, 1], ct2[i]
            else:
                n2[i, 0], n2[i, 1], t2[i] = cn2[i, 0], cn2[i, 1], ct2[i]
            c += 1
        ncount[i] = c


@njit(cache=True)
def free_velocities(v, minv, gravity, load, dt, drive_index, drive_pos, step, vstar):
    """Phase 1: velocities under gravity and the loads alone; the driven node follows its
    trajectory.  Returns the largest |vx| + |vy| (the scale of the motion at hand)."""
    vmax = 0.0
    for i in range(v.shape[0]):
        if minv[i] > 0.0:
            vstar[i, 0] = v[i, 0] + dt * minv[i] * load[i, 0]
            vstar[i, 1] = v[i, 1] + dt * (minv[i] * load[i, 1] - gravity)
        else:
            vstar[i, 0] = 0.0
            vstar[i, 1] = 0.0
    if drive_index >= 0:
        vstar[drive_index, 0] = (drive_pos[step + 1, 0] - drive_pos[step, 0]) / dt
        vstar[drive_index, 1] = (drive_pos[step + 1, 1] - drive_pos[step, 1]) / dt
    for i in range(v.shape[0]):
        vmax = max(vmax, abs(vstar[i, 0]) + abs(vstar[i, 1]))
    return vmax


@njit(cache=True)
def engage_links(length, h, dt, taut_only, active, target):
    """Phase 2: links start engaged if taut or nearly so (within TAUT_BAND of their length: a pull
    through a run of nearly taut links would otherwise reach one link further per iteration).  A
    slack link engaged later closes its gap within the step: its extension rate is gap/dt."""
    for k in range(length.size):
        gap = h - length[k]
        if taut_only:
            active[k] = gap <= TAUT_BAND * h
            target[k] = gap / dt if gap > TAUT_BAND * h else 0.0
        else:
            active[k] = True
            target[k] = 0.0


@njit(cache=True)
def contact_candidates(x, v, vstar, minv, floor, obstacles, step, dt, ltol, cand):
    """Phase 3: the contacts predicted to touch within the step, at most two per node, with their
    normals and target normal velocities (floor: land exactly, or Newton's v+ = -e v-; a disc:
    follow its surface)."""
    has_floor, floor_y, restitution = floor
    obs_c, obs_r, obs_on, obs_v = obstacles
    ccount, cn1, cn2, ct1, ct2, ckind1, ckind2 = cand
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
def _contact_impulses(W, base, f, minv, vstar, ncount, n1, n2, i):
    """Impulses p1, p2 along the active normals of node i: b - u = minv (p1 n1 + p2 n2)."""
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
def review_contacts(e, minv, vstar, active, target, cand, on1, on2, ws, scale):
    """One pass of the contact active set: release a contact that pulls, engage one that would be
    penetrated, and release the contacts that clamp a link they would stretch.  Returns whether
    anything changed."""
    ccount, cn1, cn2, ct1, ct2, _, _ = cand
    W, base, f, _, _, _, _, _, _, _, degen, ncount, n1, n2, _, _ = ws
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
        p1, p2 = _contact_impulses(W, base, f, minv, vstar, ncount, n1, n2, i)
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
            vx, vy = _velocity(W, base, f, i)
            if first_is_1 and ct2[i] - (cn2[i, 0] * vx + cn2[i, 1] * vy) > ptol * minv[i]:
                on2[i] = True
                changed = True
            elif not first_is_1 and ct1[i] - (cn1[i, 0] * vx + cn1[i, 1] * vy) > ptol * minv[i]:
                on1[i] = True
                changed = True
    return changed


@njit(cache=True)
def review_links(e, length, h, dt, ltol, active, ws, scale):
    """One pass of the slack-link active set, once the contacts have settled.  A taut link at zero
    tension stays engaged: only a compressive impulse beyond RELEASE_TOL of the scale lets it go,
    and of a run of compressed links only the local minima of the impulse go (the most compressed
    of each stretch), as a push on one end of a taut run slackens the link it pushes on, not the
    whole run, while a chain bunching everywhere releases many at once.  Otherwise a slack link
    that would over-stretch within the step is engaged.  Returns whether anything changed."""
    W, base, f, lam = ws[0], ws[1], ws[2], ws[3]
    n = e.shape[0]
    released = False
    limit = -RELEASE_TOL * scale
    prev_active = False  # active[k - 1] as it was before this pass
    for k in range(n):
        here = active[k]
        if here and lam[k] < limit:
            left = k == 0 or not prev_active or lam[k - 1] >= limit or lam[k] <= lam[k - 1]
            right = k == n - 1 or not active[k + 1] or lam[k + 1] >= limit or lam[k] < lam[k + 1]
            if left and right:
                active[k] = False
                released = True
        prev_active = here
    if released:
        return True
    changed = False
    for k in range(n):
        if not active[k]:
            vx1, vy1 = _velocity(W, base, f, k + 1)
            vx0, vy0 = _velocity(W, base, f, k)
            ext = e[k, 0] * (vx1 - vx0) + e[k, 1] * (vy1 - vy0)
            if h - length[k] - dt * ext < -ltol:
                active[k] = True
                changed = True
    return changed


@njit(cache=True)
def settle(e, length, h, dt, ltol, minv, mass, vstar, vmax, gravity, taut_only, contacts, active, target, cand,
           on1, on2, ws, m_links, lcand, lwork):
    """Phase 4: the primal-dual active-set iteration on the symmetric tridiagonal link system:
    the contacts first (the nodes' through their projectors, then the ``m_links`` link contacts,
    settle_link_contacts), then, once they have settled, the slack links.  Returns the iterations
    taken, or -1 if the set did not settle within MAX_ACTIVE_SET."""
    ccount, cn1, cn2, ct1, ct2, _, _ = cand
    W, base, f, lam, lower, diag, upper, rhs, cp, dp, degen, ncount, n1, n2, t1, t2 = ws
    for it in range(MAX_ACTIVE_SET):
        _gather(ccount, cn1, cn2, ct1, ct2, on1, on2, ncount, n1, n2, t1, t2)
        node_operators(minv, vstar, ncount, n1, n2, t1, t2, W, base)
        solve_links(e, W, base, active, target, lam, lower, diag, upper, rhs, cp, dp, degen)
        link_forces(e, lam, f)
        # thresholds relative to the impulses at hand (at least the momentum of a node), so that
        # roundoff of the O(N^2)-conditioned solve does not flip a constraint
        scale = mass[1] * (dt * gravity + vmax + h / dt * 1e-3)
        for k in range(e.shape[0]):
            scale = max(scale, abs(lam[k]))
        if m_links > 0 and settle_link_contacts(e, W, base, active, lam, f, degen, lower, diag, upper, cp, dp,
                                                m_links, lcand, lwork, scale) < 0:
            return -1
        changed = contacts and review_contacts(e, minv, vstar, active, target, cand, on1, on2, ws, scale)
        if taut_only and not changed:
            changed = review_links(e, length, h, dt, ltol, active, ws, scale)
        if not changed:
            return it + 1
    return -1


@njit(cache=True)
def apply_impulses(v, vstar, minv, mass, cand, on1, on2, ws, impulse, on_floor, m_links, lcand, lwork):
    """Phase 5: the new velocities; the contact impulse per node (accumulated; a link contact's
    is shared by its two nodes as (1 - s, s)) and which nodes rest on the floor.  Returns the
    kinetic energy the impulses removed."""
    ccount, _, _, _, _, ckind1, ckind2 = cand
    W, base, f, ncount = ws[0], ws[1], ws[2], ws[11]
    lk, ls, p = lcand[0], lcand[1], lwork[3]
    for j in range(m_links):
        impulse[lk[j]] += (1.0 - ls[j]) * p[j]
        impulse[lk[j] + 1] += ls[j] * p[j]
    de = 0.0
    for i in range(v.shape[0]):
        vx, vy = _velocity(W, base, f, i)
        on_floor[i] = False
        if minv[i] > 0.0:
            de += 0.5 * mass[i] * (vstar[i, 0] ** 2 + vstar[i, 1] ** 2 - vx * vx - vy * vy)
            if ncount[i] > 0:
                ux = vstar[i, 0] + minv[i] * f[i, 0]
                uy = vstar[i, 1] + minv[i] * f[i, 1]
                impulse[i] += mass[i] * np.sqrt((vx - ux) ** 2 + (vy - uy) ** 2)
                if (on1[i] and ckind1[i] == -1) or (on2[i] and ccount[i] == 2 and ckind2[i] == -1):
                    on_floor[i] = True
        v[i, 0] = vx
        v[i, 1] = vy
    return de


@njit(cache=True)
def link_contact_candidates(x, vstar, minv, obstacles, step, dt, ltol, lcand):
    """Phase 3b: the links that a disc is predicted to touch within the step in their interior
    (the closest point at a fraction s of the link, EDGE < s < 1 - EDGE; nearer an end, the node
    is the contact), with the outward normal there and the target normal velocity of the point
    (1 - s) v_k + s v_k+1: the disc's, less gap/dt, so that the link lands on the disc or is
    pushed back out of it within the step.  Returns their number, or -1 if a disc touches more
    than MAX_LINK_CONTACTS links."""
    obs_c, obs_r, obs_on, obs_v, obs_links = obstacles
    lk, ls, ln, lt = lcand
    m = 0
    for j in range(obs_r.size):
        if not obs_links[j] or not (obs_on[j, step] and obs_on[j, step + 1]):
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
            if found == MAX_LINK_CONTACTS:
                return -1
            lk[m], ls[m], ln[m, 0], ln[m, 1] = k, s, nx, ny
            lt[m] = nx * obs_v[j, 0] + ny * obs_v[j, 1] - gap / dt
            m += 1
            found += 1
    return m


@njit(cache=True)
def _solve_dense(S, b, idx, na, p):
    """p[idx[:na]] = S[idx, idx]^-1 b[idx] by Gaussian elimination with partial pivoting (na is
    a handful of contacts).  Returns False if the matrix is singular."""
    a = np.empty((na, na + 1))
    for r in range(na):
        for c in range(na):
            a[r, c] = S[idx[r], idx[c]]
        a[r, na] = b[idx[r]]
    for c in range(na):
        piv = c
        for r in range(c + 1, na):
            if abs(a[r, c]) > abs(a[piv, c]):
                piv = r
        if a[piv, c] == 0.0:
            return False
        for q in range(na + 1):
            a[c, q], a[piv, q] = a[piv, q], a[c, q]
        for r in range(c + 1, na):
            w = a[r, c] / a[c, c]
            for q in range(c, na + 1):
                a[r, q] -= w * a[c, q]
    for r in range(na - 1, -1, -1):
        acc = a[r, na]
        for c in range(r + 1, na):
            acc -= a[r, c] * p[idx[c]]
        p[idx[r]] = acc / a[r, r]
    return True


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
def settle_link_contacts(e, W, base, active, lam, f, degen, lower, diag, upper, cp, dp, m, lcand, lwork, scale):
    """Phase 4b: the impulses p >= 0 of the link contacts, once the link impulses lam and the net
    link impulses f are known without them.  A unit impulse on contact j (n_j (1 - s_j) on node k_j,
    n_j s_j on node k_j + 1) changes the link impulses by y_j = A^-1 D W g_j (one more tridiagonal
    solve on the same operator A); the contacts' normal velocities then change by S p, with
    S_ij = G_i W (g_j - D^T y_j), and the active contacts meet their targets: S_AA p_A = t_A - G_A u,
    an active set over the contacts (release one that pulls, engage one that would be penetrated).
    Then lam += Y p and f += the contacts' and the links' impulses.  Returns the iterations taken,
    or -1 if the set did not settle or S was singular."""
    lk, ls, ln, lt = lcand
    Y, S, b, p, on, idx, rhs, u = lwork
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
        u0x0, u0y0 = _velocity(W, base, f, ki)
        u0x1, u0y1 = _velocity(W, base, f, ki + 1)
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
        if na > 0 and not _solve_dense(S, b, idx, na, p):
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


@njit(cache=True)
def moreau_run(x, v, model, run, rec):
    """Moreau-Jean time stepping (theta = 1) with exact links, unilateral contacts and projection.

    ``model`` = (minv, mass, h, gravity, taut_only, floor = (has_floor, y, e), drive_index,
    drive_pos, obstacles = (centres, radii, present, link contact), load); ``run`` = (dt, n_steps,
    record_every); ``rec`` = the record arrays (x, v, tension, contact impulse, impact loss,
    active-set iterations).  Each step goes through the phases free_velocities, engage_links,
    contact_candidates (contacts start engaged except at a node whose link has just gone taut: a
    jerk lifts it), settle, apply_impulses, then a drift and project_positions.  Records every
    ``record_every`` steps.  Returns (status, step)."""
    minv, mass, h, gravity, taut_only, floor, drive_index, drive_pos, obstacles, load = model
    dt, n_steps, record_every = run
    rec_x, rec_v, rec_tension, rec_impulse, rec_loss, rec_iters = rec
    obs_c, obs_r, obs_on, obs_links = obstacles
    N1 = x.shape[0]
    n = N1 - 1
    nobs = obs_r.size
    contacts = floor[0] or nobs > 0
    vstar = np.empty_like(v)
    e = np.empty((n, 2))
    length = np.empty(n)
    ws = (np.empty((N1, 3)), np.empty_like(v), np.empty_like(v), np.zeros(n), np.empty(n), np.empty(n), np.empty(n),
          np.empty(n), np.empty(n), np.empty(n), np.zeros(n, dtype=np.bool_), np.zeros(N1, dtype=np.int64),
          np.zeros((N1, 2)), np.zeros((N1, 2)), np.zeros(N1), np.zeros(N1))
    W, lam, lower, diag, upper, rhs, cp, dp, degen = ws[0], ws[3], ws[4], ws[5], ws[6], ws[7], ws[8], ws[9], ws[10]
    lam_p = np.zeros(n)
    active_p = np.ones(n, dtype=np.bool_)
    target = np.zeros(n)
    active = np.ones(n, dtype=np.bool_)
    was_taut = np.ones(n, dtype=np.bool_)
    cand = (np.zeros(N1, dtype=np.int64), np.zeros((N1, 2)), np.zeros((N1, 2)), np.zeros(N1), np.zeros(N1),
            np.zeros(N1, dtype=np.int64), np.zeros(N1, dtype=np.int64))  # count, normals, targets, kinds
    on1 = np.zeros(N1, dtype=np.bool_)
    on2 = np.zeros(N1, dtype=np.bool_)
    on_floor = np.zeros(N1, dtype=np.bool_)
    impulse = np.zeros(N1)
    obs_v = np.zeros((max(nobs, 1), 2))
    ml = MAX_LINK_CONTACTS * max(nobs, 1)
    lcand = (np.zeros(ml, dtype=np.int64), np.zeros(ml), np.zeros((ml, 2)), np.zeros(ml))  # link, s, normal, target
    lwork = (np.zeros((ml, n)), np.zeros((ml, ml)), np.zeros(ml), np.zeros(ml), np.zeros(ml, dtype=np.bool_),
             np.zeros(ml, dtype=np.int64), np.zeros(n), np.zeros(ml))  # Y, S, b, p, on, idx, rhs, u
    link_contacts = False
    for j in range(nobs):
        link_contacts = link_contacts or obs_links[j]
    m_links = 0
    loss = 0.0
    r = 0
    iters = 0
    ltol = LENGTH_TOL * h * n
    for step in range(n_steps):
        vmax = free_velocities(v, minv, gravity, load, dt, drive_index, drive_pos, step, vstar)
        for j in range(nobs):
            obs_v[j, 0] = (obs_c[j, step + 1, 0] - obs_c[j, step, 0]) / dt
            obs_v[j, 1] = (obs_c[j, step + 1, 1] - obs_c[j, step, 1]) / dt
        unit_links(x, e, length)
        engage_links(length, h, dt, taut_only, active, target)
        if contacts:
            contact_candidates(x, v, vstar, minv, floor, (obs_c, obs_r, obs_on, obs_v), step, dt, ltol, cand)
        if link_contacts:
            m_links = link_contact_candidates(x, vstar, minv, (obs_c, obs_r, obs_on, obs_v, obs_links), step, dt, ltol,
                                              lcand)
            if m_links < 0:
                return ACTIVE_SET_FAILED, step
            lwork[3][:] = 0.0
        for i in range(N1):
            jerk = (i > 0 and active[i - 1] and not was_taut[i - 1]) or (i < n and active[i] and not was_taut[i])
            on1[i] = cand[0][i] >= 1 and not jerk
            on2[i] = cand[0][i] >= 2 and not jerk
        it = settle(e, length, h, dt, ltol, minv, mass, vstar, vmax, gravity, taut_only, contacts, active, target,
                    cand, on1, on2, ws, m_links, lcand, lwork)
        if it < 0:
            return ACTIVE_SET_FAILED, step
        iters = max(iters, it)
        for k in range(n):
            was_taut[k] = active[k]
        loss += apply_impulses(v, vstar, minv, mass, cand, on1, on2, ws, impulse, on_floor, m_links, lcand, lwork)
        for i in range(N1):
            x[i, 0] += dt * v[i, 0]
            x[i, 1] += dt * v[i, 1]
        if drive_index >= 0:
            x[drive_index, 0] = drive_pos[step + 1, 0]
            x[drive_index, 1] = drive_pos[step + 1, 1]
        done = project_positions(x, minv, h, taut_only, on_floor, floor[1], floor[0], obs_c[:, step + 1, :], obs_r,
                                 obs_on[:, step + 1], nobs, PROJECTION_TOL * h * n, e, length, W, lam_p, lower, diag,
                                 upper, rhs, cp, dp, active_p, active, degen)
        if done < 0:
            return PROJECTION_FAILED, step
        if (step + 1) % record_every == 0:
            for i in range(N1):
                if not (np.isfinite(x[i, 0]) and np.isfinite(x[i, 1])):
                    return NONFINITE, step
            rec_x[r] = x
            rec_v[r] = v
            for k in range(n):
                rec_tension[r, k] = lam[k] / dt
            rec_impulse[r] = impulse
            impulse[:] = 0.0
            rec_loss[r] = loss
            rec_iters[r] = iters
            iters = 0
            r += 1
    return OK, n_steps


@njit(cache=True)
def _floor_projectors(minv, on, W):
    """W_i = minv_i (I - e_y e_y^T) on the floor (a node there moves only along it), minv_i I off it."""
    for i in range(minv.size):
        _set_projector(W, i, minv[i], 1 if on[i] else 0, 0.0, 1.0)


@njit(cache=True)
def _shake(x, xn, d0, W, h, tol, total, lam, lower, diag, upper, rhs, cp, dp):
    """SHAKE: Newton on the link lengths of xn, moving node k by a_k W_k d0_k and node k+1 by
    -a_k W_k+1 d0_k (the links' directions at the start of the step), until every
    (|d|^2 - h^2)/2 is within ``tol`` (a length squared: tol/h in length).  Returns converged."""
    n = d0.shape[0]
    for _ in range(MAX_PROJECTION):
        worst = 0.0
        for k in range(n):
            dx = xn[k + 1, 0] - xn[k, 0]
            dy = xn[k + 1, 1] - xn[k, 1]
            g = 0.5 * (dx * dx + dy * dy - h * h)
            rhs[k] = g
            worst = max(worst, abs(g))
            diag[k] = _wdot(W, k, dx, dy, d0[k, 0], d0[k, 1]) + _wdot(W, k + 1, dx, dy, d0[k, 0], d0[k, 1])
            lower[k] = -_wdot(W, k, dx, dy, d0[k - 1, 0], d0[k - 1, 1]) if k > 0 else 0.0
            upper[k] = -_wdot(W, k + 1, dx, dy, d0[k + 1, 0], d0[k + 1, 1]) if k < n - 1 else 0.0
            if diag[k] == 0.0:  # both ends immobile along the link: nothing to solve for
                diag[k] = 1.0
                rhs[k] = 0.0
        if worst <= tol:
            return True
        thomas(lower, diag, upper, rhs, lam, cp, dp)
        for k in range(n):
            a = lam[k]
            total[k] += a
            xn[k, 0] += a * (W[k, 0] * d0[k, 0] + W[k, 1] * d0[k, 1])
            xn[k, 1] += a * (W[k, 1] * d0[k, 0] + W[k, 2] * d0[k, 1])
            xn[k + 1, 0] -= a * (W[k + 1, 0] * d0[k, 0] + W[k + 1, 1] * d0[k, 1])
            xn[k + 1, 1] -= a * (W[k + 1, 1] * d0[k, 0] + W[k + 1, 2] * d0[k, 1])
    return False


@njit(cache=True)
def _free_energy(x, v, minv, mass, gravity):
    """Kinetic plus potential energy of the free nodes (a pinned or driven node's is not the chain's)."""
    E = 0.0
    for i in range(x.shape[0]):
        if minv[i] > 0.0:
            E += mass[i] * (0.5 * (v[i, 0] ** 2 + v[i, 1] ** 2) + gravity * x[i, 1])
    return E


@njit(cache=True)
def _drive_work(d, dirs, amount, scale, step_dx):
    """Work the driven node d does on the rest of the chain over a step, through its links: the
    links' impulse on it, J = amount_k dirs_k / scale (+ on node k, - on node k+1), against its
    displacement, -J.dx (a rigid link does no net work, so what its far node gains the driven
    node gives)."""
    n = dirs.shape[0]
    jx, jy = 0.0, 0.0
    if d < n:
        jx += amount[d] * dirs[d, 0] / scale
        jy += amount[d] * dirs[d, 1] / scale
    if d > 0:
        jx -= amount[d - 1] * dirs[d - 1, 0] / scale
        jy -= amount[d - 1] * dirs[d - 1, 1] / scale
    return -(jx * step_dx[0] + jy * step_dx[1])


@njit(cache=True)
def rattle_run(x, v, model, run, rec):
    """RATTLE (second order in smooth motion; symplectic with pinned ends alone) with rigid links,
    pinned and driven ends, loads and a smooth inelastic floor held by an active set at the
    position stage.

    Each step: half kick; drift (the driven node to its next position); nodes on the floor or
    predicted below it are held on it (they move only along it) while SHAKE restores the link
    lengths with the links' directions at the start; a held node whose floor reaction would pull
    is released, and a free node that ends below the floor is held, until the set settles; then the
    second half kick and the velocity constraints at the new positions (a held node's vertical
    velocity is zero: a landing is inelastic).  ``model``, ``run`` and ``rec`` as in moreau_run
    (the disc arrays must be empty).  Returns (status, step)."""
    minv, mass, h, gravity, _, floor, drive_index, drive_pos, _, load = model
    has_floor, floor_y = floor[0], floor[1]
    dt, n_steps, record_every = run
    rec_x, rec_v, rec_tension, rec_impulse, rec_loss, rec_iters = rec
    N1 = x.shape[0]
    n = N1 - 1
    d0 = np.empty((n, 2))
    e = np.empty((n, 2))
    length = np.empty(n)
    W = np.zeros((N1, 3))
    lam = np.zeros(n)
    mu = np.zeros(n)
    lower = np.empty(n)
    diag = np.empty(n)
    upper = np.empty(n)
    rhs = np.empty(n)
    cp = np.empty(n)
    dp = np.empty(n)
    xn = np.empty_like(x)
    xfree = np.empty_like(x)
    vh = np.empty_like(v)
    total = np.zeros(n)
    on = np.zeros(N1, dtype=np.bool_)
    was_on = np.zeros(N1, dtype=np.bool_)  # the floor's set at the start of the step: a node not in it lands
    if has_floor:
        for i in range(N1):
            on[i] = minv[i] > 0.0 and x[i, 1] <= floor_y + LENGTH_TOL * h * n
    impulse = np.zeros(N1)
    loss = 0.0
    iters = 0
    r = 0
    ptol = PROJECTION_TOL * h * n
    for step in range(n_steps):
        for k in range(n):
            d0[k, 0] = x[k + 1, 0] - x[k, 0]
            d0[k, 1] = x[k + 1, 1] - x[k, 1]
        for i in range(N1):
            free = minv[i] > 0.0
            vh[i, 0] = v[i, 0] + 0.5 * dt * minv[i] * load[i, 0] * free
            vh[i, 1] = v[i, 1] + 0.5 * dt * (minv[i] * load[i, 1] - gravity) * free
            xfree[i, 0] = x[i, 0] + dt * vh[i, 0] * free
            xfree[i, 1] = x[i, 1] + dt * vh[i, 1] * free
        if drive_index >= 0:
            xfree[drive_index, 0] = drive_pos[step + 1, 0]
            xfree[drive_index, 1] = drive_pos[step + 1, 1]
        if has_floor:
            for i in range(N1):
                was_on[i] = on[i]
                on[i] = on[i] or (minv[i] > 0.0 and xfree[i, 1] < floor_y)
        settled = False
        for it in range(MAX_ACTIVE_SET):
            if has_floor or step == 0:
                _floor_projectors(minv, on, W)
            for i in range(N1):
                xn[i, 0] = xfree[i, 0]
                xn[i, 1] = floor_y if on[i] else xfree[i, 1]
            total[:] = 0.0
            if not _shake(x, xn, d0, W, h, ptol * h, total, lam, lower, diag, upper, rhs, cp, dp):
                return PROJECTION_FAILED, step
            if not has_floor:
                settled = True
                break
            changed = False
            for i in range(N1):
                if minv[i] == 0.0:
                    continue
                if on[i]:
                    # where the links alone would put the node: below the floor, the floor pushes
                    dy = 0.0
                    if i > 0:
                        dy -= total[i - 1] * minv[i] * d0[i - 1, 1]
                    if i < n:
                        dy += total[i] * minv[i] * d0[i, 1]
                    if xfree[i, 1] + dy > floor_y + ptol:
                        on[i] = False
                        changed = True
                elif xn[i, 1] < floor_y - ptol:
                    on[i] = True
                    changed = True
            if not changed:
                settled = True
                iters = max(iters, it + 1)
                break
        if not settled:
            return ACTIVE_SET_FAILED, step
        for i in range(N1):  # the floor's impulse over the position stage, on the nodes it holds
            if on[i] and minv[i] > 0.0:
                dy = (total[i] * d0[i, 1] if i < n else 0.0) - (total[i - 1] * d0[i - 1, 1] if i > 0 else 0.0)
                impulse[i] += mass[i] * max(floor_y - xfree[i, 1] - minv[i] * dy, 0.0) / dt
        # a landing step (a node newly held) is balanced for energy: its start, while x and v are
        # still the step's, and the work of the loads (exact for constant forces) and of the drive
        landing, e_start, work = False, 0.0, 0.0
        for i in range(N1):
            landing = landing or (on[i] and not was_on[i])
        if landing:
            e_start = _free_energy(x, v, minv, mass, gravity)
            if drive_index >= 0:
                work = _drive_work(drive_index, d0, total, dt, drive_pos[step + 1] - drive_pos[step])
            for i in range(N1):
                if minv[i] > 0.0:
                    work += load[i, 0] * (xn[i, 0] - x[i, 0]) + load[i, 1] * (xn[i, 1] - x[i, 1])
        # second half kick, then the velocity constraints at the new positions
        for i in range(N1):
            free = minv[i] > 0.0
            vx = (xn[i, 0] - x[i, 0]) / dt + 0.5 * dt * minv[i] * load[i, 0] * free
            vy = (xn[i, 1] - x[i, 1]) / dt + 0.5 * dt * (minv[i] * load[i, 1] - gravity) * free
            if on[i]:
                impulse[i] += mass[i] * abs(vy)
                vy = 0.0
            v[i, 0] = vx
            v[i, 1] = vy
            x[i, 0] = xn[i, 0]
            x[i, 1] = xn[i, 1]
        if drive_index >= 0:
            v[drive_index, 0] = (drive_pos[step + 1, 0] - drive_pos[step, 0]) / dt
            v[drive_index, 1] = (drive_pos[step + 1, 1] - drive_pos[step, 1]) / dt
        unit_links(x, e, length)
        for k in range(n):
            ex, ey = e[k, 0], e[k, 1]
            diag[k] = _wdot(W, k, ex, ey, ex, ey) + _wdot(W, k + 1, ex, ey, ex, ey)
            lower[k] = -_wdot(W, k, ex, ey, e[k - 1, 0], e[k - 1, 1]) if k > 0 else 0.0
            upper[k] = -_wdot(W, k + 1, ex, ey, e[k + 1, 0], e[k + 1, 1]) if k < n - 1 else 0.0
            rhs[k] = ex * (v[k + 1, 0] - v[k, 0]) + ey * (v[k + 1, 1] - v[k, 1])
            if diag[k] == 0.0:
                diag[k] = 1.0
                rhs[k] = 0.0
        thomas(lower, diag, upper, rhs, mu, cp, dp)
        for k in range(n):
            a = mu[k]
            v[k, 0] += a * (W[k, 0] * e[k, 0] + W[k, 1] * e[k, 1])
            v[k, 1] += a * (W[k, 1] * e[k, 0] + W[k, 2] * e[k, 1])
            v[k + 1, 0] -= a * (W[k + 1, 0] * e[k, 0] + W[k + 1, 1] * e[k, 1])
            v[k + 1, 1] -= a * (W[k + 1, 1] * e[k, 0] + W[k + 1, 2] * e[k, 1])
        if landing:
            # an inelastic landing: the energy it removes (from the landing nodes and, through the
            # links' jerk, from their neighbours) is what the step's energy balance misses; on
            # other steps the floor does no work (a resting node's reaction only cancels gravity)
            if drive_index >= 0:
                work += _drive_work(drive_index, e, mu, dt, drive_pos[step + 1] - drive_pos[step])  # its velocity stage
            loss += e_start + work - _free_energy(x, v, minv, mass, gravity)
        if (step + 1) % record_every == 0:
            for i in range(N1):
                if not (np.isfinite(x[i, 0]) and np.isfinite(x[i, 1])):
                    return NONFINITE, step
            rec_x[r] = x
            rec_v[r] = v
            for k in range(n):
                rec_tension[r, k] = (total[k] * h / dt + mu[k]) / dt
            rec_impulse[r] = impulse
            impulse[:] = 0.0
            rec_loss[r] = loss
            rec_iters[r] = iters
            iters = 0
            r += 1
    return OK, n_steps
