"""Moreau-Jean impulse time stepping (theta = 1) with exact links, unilateral contacts and a
projection back onto the links after every step; first order, dissipative at impacts.

Each step (:func:`moreau_run`) goes through the phases free_velocities, engage_links, the
contact candidates (:mod:`._contacts`, :mod:`._link_contacts`), settle (the primal-dual active
set on the tridiagonal link system), apply_impulses, then a drift and project_positions.  A new
per-link force goes into :func:`._forces.applied_forces` (read by free_velocities); a new
constraint on the links into settle's active set, beside review_links, as the lock angle's
(:mod:`._locks`) went.

Speed: :func:`moreau_run` unpacks the structures of :mod:`._data` into arrays once a run, outside
the time loop, and every phase takes plain arrays (a structure held in a variable or passed on
costs a reference count of each of its arrays at every use: a step a third slower).  Keep it so.
Numba's cache checks a kernel's own file only: a cached caller keeps the compiled code of a
callee edited in another module, so clear ``__pycache__`` here after an edit before timing.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ._contacts import contact_candidates, gather, node_operators, review_contacts
from ._data import (
    ACTIVE_SET_FAILED,
    LENGTH_TOL,
    LINK_CONTACTS_FULL,
    LOCKS_FULL,
    MAX_PROJECTION,
    NONFINITE,
    OK,
    PROJECTION_FAILED,
    PROJECTION_TOL,
    Data,
    Inputs,
    Model,
    Records,
)
from ._forces import applied_forces
from ._linalg import assemble, link_forces, set_projector, solve_links, thomas, unit_links, velocity
from ._link_contacts import link_contact_candidates, settle_link_contacts
from ._locks import MAX_REDO, link_contacts_as_constraints, lock_candidates, lock_violations, settle_constraints
from ._record import record

MAX_ACTIVE_SET = 100  # iterations of the contact/slack-link active set in one step
TAUT_BAND = 1e-6  # (x L/N) a link shorter than its length by less than this starts a step engaged
RELEASE_TOL = 1e-8  # (x the impulse scale) a link goes slack only under a compression beyond this
JOIN_TOL = 1e-10  # (x L/N) in the projection, a slack link this close to its length joins


@njit(cache=True)
def free_velocities(x, v, vstar, force, minv, load, joint_k, lock, lock_k, h, gravity, d, drive, step, dt):
    """Phase 1: velocities under gravity and the applied forces alone; the driven node d (-1 for
    none) follows its trajectory.  Returns the largest |vx| + |vy| (the scale of the motion)."""
    applied_forces(load, joint_k, lock, lock_k, h, x, force)
    for i in range(v.shape[0]):
        if minv[i] > 0.0:
            vstar[i, 0] = v[i, 0] + dt * minv[i] * force[i, 0]
            vstar[i, 1] = v[i, 1] + dt * (minv[i] * force[i, 1] - gravity)
        else:
            vstar[i, 0] = 0.0
            vstar[i, 1] = 0.0
    if d >= 0:
        vstar[d, 0] = (drive[step + 1, 0] - drive[step, 0]) / dt
        vstar[d, 1] = (drive[step + 1, 1] - drive[step, 1]) / dt
    vmax = 0.0
    for i in range(v.shape[0]):
        vmax = max(vmax, abs(vstar[i, 0]) + abs(vstar[i, 1]))
    return vmax


@njit(cache=True)
def engage_links(h, taut_only, length, active, target, dt):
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
def review_links(W, base, f, e, length, active, lam, h, dt, ltol, scale):
    """One pass of the slack-link active set, once the contacts have settled.  A taut link at zero
    tension stays engaged: only a compressive impulse beyond RELEASE_TOL of the scale lets it go,
    and of a run of compressed links only the local minima of the impulse go (the most compressed
    of each stretch), as a push on one end of a taut run slackens the link it pushes on, not the
    whole run, while a chain bunching everywhere releases many at once.  Otherwise a slack link
    that would over-stretch within the step is engaged.  Returns whether anything changed."""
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
            vx1, vy1 = velocity(W, base, f, k + 1)
            vx0, vy0 = velocity(W, base, f, k)
            ext = e[k, 0] * (vx1 - vx0) + e[k, 1] * (vy1 - vy0)
            if h - length[k] - dt * ext < -ltol:
                active[k] = True
                changed = True
    return changed


@njit(cache=True)
def settle(minv, mass, h, gravity, taut_only, vstar, ncount, n1, n2, t1, t2, W, base, f, ccount, cn1, cn2, ct1, ct2,
           on1, on2, e, length, lam, active, target, lower, diag, upper, rhs, cp, dp, degen, lk, ls, ln, lt, Y, S, b,
           p, lon, idx, lrhs, u, dt, ltol, vmax, contacts, m_links):
    """Phase 4: the primal-dual active-set iteration on the symmetric tridiagonal link system:
    the contacts first (the nodes' through their projectors, then the ``m_links`` link contacts,
    settle_link_contacts), then, once they have settled, the slack links.  Returns the iterations
    taken, or -1 if the set did not settle within MAX_ACTIVE_SET."""
    for it in range(MAX_ACTIVE_SET):
        gather(ccount, cn1, cn2, ct1, ct2, on1, on2, ncount, n1, n2, t1, t2)
        node_operators(minv, vstar, ncount, n1, n2, t1, t2, W, base)
        solve_links(e, W, base, active, target, lam, lower, diag, upper, rhs, cp, dp, degen)
        link_forces(e, lam, f)
        # thresholds relative to the impulses at hand (at least the momentum of a node), so that
        # roundoff of the O(N^2)-conditioned solve does not flip a constraint
        scale = mass[1] * (dt * gravity + vmax + h / dt * 1e-3)
        for k in range(lam.size):
            scale = max(scale, abs(lam[k]))
        if m_links > 0 and settle_link_contacts(lk, ls, ln, lt, Y, S, b, p, lon, idx, lrhs, u, e, active, lam, W,
                                                base, f, lower, diag, upper, cp, dp, degen, m_links, scale) < 0:
            return -1
        changed = contacts and review_contacts(minv, ccount, cn1, cn2, ct1, ct2, on1, on2, W, base, f, vstar, ncount,
                                               n1, n2, e, active, target, degen, scale)
        if taut_only and not changed:
            changed = review_links(W, base, f, e, length, active, lam, h, dt, ltol, scale)
        if not changed:
            return it + 1
    return -1


@njit(cache=True)
def settle_locked(minv, mass, h, gravity, taut_only, vstar, ncount, n1, n2, t1, t2, W, base, f, ccount, cn1, cn2, ct1,
                  ct2, on1, on2, e, length, lam, active, target, lower, diag, upper, rhs, cp, dp, degen, ca, cg, ct, cY,
                  cS, cb, cp_, con, cidx, crhs, cu, dt, ltol, vmax, contacts, m_all):
    """As :func:`settle`, with the lock: the ``m_all`` link contacts and joints at the lock in one
    set (:func:`._locks.settle_constraints`)."""
    for it in range(MAX_ACTIVE_SET):
        gather(ccount, cn1, cn2, ct1, ct2, on1, on2, ncount, n1, n2, t1, t2)
        node_operators(minv, vstar, ncount, n1, n2, t1, t2, W, base)
        solve_links(e, W, base, active, target, lam, lower, diag, upper, rhs, cp, dp, degen)
        link_forces(e, lam, f)
        scale = mass[1] * (dt * gravity + vmax + h / dt * 1e-3)
        for k in range(lam.size):
            scale = max(scale, abs(lam[k]))
        if m_all > 0 and settle_constraints(ca, cg, ct, cY, cS, cb, cp_, con, cidx, crhs, cu, e, active, lam, W, base,
                                            f, lower, diag, upper, cp, dp, degen, m_all, scale) < 0:
            return -1
        changed = contacts and review_contacts(minv, ccount, cn1, cn2, ct1, ct2, on1, on2, W, base, f, vstar, ncount,
                                               n1, n2, e, active, target, degen, scale)
        if taut_only and not changed:
            changed = review_links(W, base, f, e, length, active, lam, h, dt, ltol, scale)
        if not changed:
            return it + 1
    return -1


@njit(cache=True)
def apply_impulses(v, minv, mass, W, base, f, vstar, ncount, impulse, on_floor, lk, ls, p, ccount, on1, on2, kind1,
                   kind2, m_links):
    """Phase 5: the new velocities; the contact impulse per node (accumulated; a link contact's
    is shared by its two nodes as (1 - s, s)) and which nodes rest on the floor.  Returns the
    kinetic energy the impulses removed."""
    for j in range(m_links):
        impulse[lk[j]] += (1.0 - ls[j]) * p[j]
        impulse[lk[j] + 1] += ls[j] * p[j]
    de = 0.0
    for i in range(v.shape[0]):
        vx, vy = velocity(W, base, f, i)
        on_floor[i] = False
        if minv[i] > 0.0:
            de += 0.5 * mass[i] * (vstar[i, 0] ** 2 + vstar[i, 1] ** 2 - vx * vx - vy * vy)
            if ncount[i] > 0:
                ux = vstar[i, 0] + minv[i] * f[i, 0]
                uy = vstar[i, 1] + minv[i] * f[i, 1]
                impulse[i] += mass[i] * np.sqrt((vx - ux) ** 2 + (vy - uy) ** 2)
                if (on1[i] and kind1[i] == -1) or (on2[i] and ccount[i] == 2 and kind2[i] == -1):
                    on_floor[i] = True
        v[i, 0] = vx
        v[i, 1] = vy
    return de


@njit(cache=True)
def project_positions(x, minv, h, taut_only, has_floor, floor_y, obs_r, obs_c, obs_on, on_floor, W, e, length, lam,
                      active, keep, lower, diag, upper, rhs, cp, dp, degen, step):
    """Newton projection of the positions onto the links, keeping nodes in contact on their
    surfaces (the floor, and the discs as they are at the end of the step).

    Rigid links, and string links that were engaged in the step, are brought to |d| = h; other
    string links only if they become over-length.  Returns the number of iterations, or -1 if
    the projection did not converge (``lam``, ``active``: the projection's Newton steps and links
    held, ``keep``: the links engaged in the step)."""
    n = e.shape[0]
    tol = PROJECTION_TOL * h * n
    s = step + 1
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
            for j in range(obs_r.size):
                if obs_on[j, s]:
                    dx = x[i, 0] - obs_c[j, s, 0]
                    dy = x[i, 1] - obs_c[j, s, 1]
                    r = np.sqrt(dx * dx + dy * dy)
                    if r < obs_r[j] * (1.0 + 1e-12) and r > 0.0:
                        x[i, 0] = obs_c[j, s, 0] + dx / r * obs_r[j]
                        x[i, 1] = obs_c[j, s, 1] + dy / r * obs_r[j]
                        if cnt == 0:
                            nx, ny = dx / r, dy / r
                        cnt += 1
            set_projector(W, i, m, cnt, nx, ny)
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
def moreau_run(model: Model, inputs: Inputs, data: Data, rec: Records, dt, n_steps, record_every):
    """``n_steps`` steps of ``dt`` from data.x, data.v (which :func:`reset` has readied), recording
    every ``record_every`` steps.  Returns (status, step, detail): the step that failed (n_steps
    if none) and its detail: the active-set iterations, or the disc whose link contacts overflowed.

    A step goes through free_velocities, the discs' velocities, engage_links, the contact
    candidates, settle, apply_impulses, the drift (the driven node to its next position) and
    project_positions."""
    # the structures are unpacked here, once a run, and the phases take plain arrays: a structure
    # held in a variable or passed on costs a reference count of each of its arrays (about 75 of
    # them) at every use, which made a step a third slower; keep them out of the time loop
    minv, mass, h, gravity, taut_only = model.minv, model.mass, model.h, model.gravity, model.taut_only
    has_floor, floor_y, restitution = model.has_floor, model.floor_y, model.restitution
    d, load = model.drive_index, model.load
    joint_k, locked, lock, lock_k = model.joint_k, model.locked, model.lock, model.lock_k
    obs_r, disc_links, capacity = model.disc_r, model.disc_links, model.disc_capacity
    drive, obs_c, obs_on = inputs.drive, inputs.disc_c, inputs.disc_on
    x, v = data.x, data.v
    lower, diag, upper, rhs, cp, dp, degen = data.solver
    e, length, lam, active, target, was_taut, lam_p, active_p = data.links
    vstar, force, W, base, f, ncount, n1, n2, t1, t2, impulse, on_floor = data.nodes
    ccount, cn1, cn2, ct1, ct2, kind1, kind2, on1, on2, disc_v = data.contacts
    lk, ls, ln, lt, Y, S, b, p, lon, idx, lrhs, u = data.link_contacts
    ca, cg, ct, cY, cS, cb, cp_, con, cidx, crhs, cu, xs, vs, imps, tauts, forced, bias, cand = data.locks
    n = e.shape[0]
    nobs = obs_r.size
    ltol = LENGTH_TOL * h * n
    contacts = has_floor or nobs > 0
    link_contacts = False
    for j in range(nobs):
        link_contacts = link_contacts or disc_links[j]
    loss = 0.0
    iters = 0
    r = 0
    for step in range(n_steps):
        if locked:  # a step redone with a joint that crossed the lock unforeseen starts from here
            xs[:] = x
            vs[:] = v
            imps[:] = impulse
            tauts[:] = was_taut
            forced[:] = False
            bias[:] = 0.0
        redo = 0
        while True:
            vmax = free_velocities(x, v, vstar, force, minv, load, joint_k, lock, lock_k, h, gravity, d, drive, step,
                                   dt)
            for j in range(nobs):
                disc_v[j, 0] = (obs_c[j, step + 1, 0] - obs_c[j, step, 0]) / dt
                disc_v[j, 1] = (obs_c[j, step + 1, 1] - obs_c[j, step, 1]) / dt
            unit_links(x, e, length)
            engage_links(h, taut_only, length, active, target, dt)
            if contacts:
                contact_candidates(x, v, vstar, minv, has_floor, floor_y, restitution, obs_r, obs_c, obs_on,
                                   disc_v, ccount, cn1, cn2, ct1, ct2, kind1, kind2, step, dt, ltol)
            m_links = 0
            if link_contacts:
                m_links = link_contact_candidates(x, vstar, minv, obs_r, obs_c, obs_on, disc_v, disc_links,
                                                  capacity, lk, ls, ln, lt, step, dt, ltol)
                if m_links < 0:
                    return LINK_CONTACTS_FULL, step, -1 - m_links
                p[:] = 0.0
            m_all = 0
            if locked:
                link_contacts_as_constraints(lk, ls, ln, lt, ca, cg, ct, m_links)
                m_all = lock_candidates(x, v, vstar, minv, lock, h, ca, cg, ct, m_links, ca.size, forced, bias, cand,
                                        dt)
                if m_all < 0:
                    return LOCKS_FULL, step, 0
                cp_[:] = 0.0
            # contacts start engaged except at a node whose link has just gone taut: a jerk lifts it
            for i in range(n + 1):
                jerk = (i > 0 and active[i - 1] and not was_taut[i - 1]) or (i < n and active[i] and not was_taut[i])
                on1[i] = ccount[i] >= 1 and not jerk
                on2[i] = ccount[i] >= 2 and not jerk
            if locked:
                it = settle_locked(minv, mass, h, gravity, taut_only, vstar, ncount, n1, n2, t1, t2, W, base, f, ccount,
                                   cn1, cn2, ct1, ct2, on1, on2, e, length, lam, active, target, lower, diag, upper,
                                   rhs, cp, dp, degen, ca, cg, ct, cY, cS, cb, cp_, con, cidx, crhs, cu, dt, ltol, vmax,
                                   contacts, m_all)
            else:
                it = settle(minv, mass, h, gravity, taut_only, vstar, ncount, n1, n2, t1, t2, W, base, f, ccount, cn1,
                            cn2, ct1, ct2, on1, on2, e, length, lam, active, target, lower, diag, upper, rhs, cp, dp,
                            degen, lk, ls, ln, lt, Y, S, b, p, lon, idx, lrhs, u, dt, ltol, vmax, contacts, m_links)
            if it < 0:
                return ACTIVE_SET_FAILED, step, 0
            for k in range(n):
                was_taut[k] = active[k]
            pp = cp_ if locked else p  # the link contacts' impulses (the first of the constraints' with a lock)
            de = apply_impulses(v, minv, mass, W, base, f, vstar, ncount, impulse, on_floor, lk, ls, pp, ccount, on1,
                                on2, kind1, kind2, m_links)
            for i in range(n + 1):
                x[i, 0] += dt * v[i, 0]
                x[i, 1] += dt * v[i, 1]
            if d >= 0:
                x[d, 0] = drive[step + 1, 0]
                x[d, 1] = drive[step + 1, 1]
            if project_positions(x, minv, h, taut_only, has_floor, floor_y, obs_r, obs_c, obs_on, on_floor, W, e,
                                 length, lam_p, active_p, active, lower, diag, upper, rhs, cp, dp, degen, step) < 0:
                return PROJECTION_FAILED, step, it
            if not locked or redo == MAX_REDO or lock_violations(x, minv, lock, forced, bias, cand) == 0:
                break
            x[:] = xs
            v[:] = vs
            impulse[:] = imps
            was_taut[:] = tauts
            redo += 1
        iters = max(iters, it)
        loss += de
        if (step + 1) % record_every == 0:
            if not record(rec, r, x, v, lam, dt, impulse, loss, iters):
                return NONFINITE, step, 0
            iters = 0
            r += 1
    return OK, n_steps, 0


@njit(cache=True)
def reset(data: Data):
    """What every run starts from: every link taut in the previous step, no node on the floor, no
    contact impulse since the last record."""
    data.links.was_taut[:] = True
    data.nodes.on_floor[:] = False
    data.nodes.impulse[:] = 0.0
