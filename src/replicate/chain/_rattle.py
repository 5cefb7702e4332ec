"""RATTLE (second order in smooth motion; symplectic with pinned ends alone) with rigid links,
pinned and driven ends, the applied forces of :mod:`._forces` and a smooth inelastic floor held
by an active set at the position stage.

Each step (:func:`rattle_step`): half kick; drift (the driven node to its next position); nodes on
the floor or predicted below it are held on it (they move only along it) while SHAKE restores
the link lengths with the links' directions at the start; a held node whose floor reaction would
pull is released, and a free node that ends below the floor is held, until the set settles; then
the second half kick and the velocity constraints at the new positions (a held node's vertical
velocity is zero: a landing is inelastic).

Speed: :func:`rattle_run` unpacks the structures of :mod:`._data` into arrays once a run, outside
the time loop, and the step takes plain arrays (a structure held in a variable or passed on costs
a reference count of each of its arrays at every use).  Keep it so.
"""

from __future__ import annotations

from numba import njit

from ._data import (
    ACTIVE_SET_FAILED,
    LENGTH_TOL,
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
from ._forces import applied_forces, joint_energy_at
from ._linalg import set_projector, thomas, unit_links, wdot
from ._record import record

MAX_ACTIVE_SET = 100  # iterations of the floor's active set in one step


@njit(cache=True)
def _floor_projectors(minv, on, W):
    """W_i = minv_i (I - e_y e_y^T) on the floor (a node there moves only along it), minv_i I off it."""
    for i in range(minv.size):
        set_projector(W, i, minv[i], 1 if on[i] else 0, 0.0, 1.0)


@njit(cache=True)
def _shake(xn, d0, total, W, lam, lower, diag, upper, rhs, cp, dp, h, tol):
    """SHAKE: Newton on the link lengths of xn, moving node k by a_k W_k d0_k and node k+1 by
    -a_k W_k+1 d0_k (the links' directions at the start of the step), until every
    (|d|^2 - h^2)/2 is within ``tol`` (a length squared: tol/h in length); the multipliers are
    summed in ``total``.  Returns converged."""
    n = d0.shape[0]
    for _ in range(MAX_PROJECTION):
        worst = 0.0
        for k in range(n):
            dx = xn[k + 1, 0] - xn[k, 0]
            dy = xn[k + 1, 1] - xn[k, 1]
            g = 0.5 * (dx * dx + dy * dy - h * h)
            rhs[k] = g
            worst = max(worst, abs(g))
            diag[k] = wdot(W, k, dx, dy, d0[k, 0], d0[k, 1]) + wdot(W, k + 1, dx, dy, d0[k, 0], d0[k, 1])
            lower[k] = -wdot(W, k, dx, dy, d0[k - 1, 0], d0[k - 1, 1]) if k > 0 else 0.0
            upper[k] = -wdot(W, k + 1, dx, dy, d0[k + 1, 0], d0[k + 1, 1]) if k < n - 1 else 0.0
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
def _position_stage(minv, floor_y, has_floor, h, W, xn, xfree, d0, total, on, lam, lower, diag, upper, rhs, cp, dp,
                    step, ptol):
    """The floor's active set around SHAKE.  Returns the iterations taken (0 without a floor),
    or -1 if SHAKE did not converge, -2 if the set did not settle."""
    N1 = xn.shape[0]
    n = N1 - 1
    for it in range(MAX_ACTIVE_SET):
        if has_floor or step == 0:
            _floor_projectors(minv, on, W)
        for i in range(N1):
            xn[i, 0] = xfree[i, 0]
            xn[i, 1] = floor_y if on[i] else xfree[i, 1]
        total[:] = 0.0
        if not _shake(xn, d0, total, W, lam, lower, diag, upper, rhs, cp, dp, h, ptol * h):
            return -1
        if not has_floor:
            return 0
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
            return it + 1
    return -2


@njit(cache=True)
def rattle_step(x, v, minv, mass, gravity, h, load, joint_k, lock, lock_k, has_floor, floor_y, d, drive, W, impulse,
                force, d0, xn, xfree, vh, total, mu, on, was_on, link_impulse, e, length, lam, lower, diag, upper, rhs,
                cp, dp, step, dt):
    """One step (the arrays of :class:`._data.Data` named as there, ``d`` the driven node or -1).
    Returns (status, iterations of the floor's set, energy a landing removed)."""
    N1 = x.shape[0]
    n = N1 - 1
    ptol = PROJECTION_TOL * h * n
    for k in range(n):
        d0[k, 0] = x[k + 1, 0] - x[k, 0]
        d0[k, 1] = x[k + 1, 1] - x[k, 1]
    applied_forces(load, joint_k, lock, lock_k, h, x, force)
    for i in range(N1):
        free = minv[i] > 0.0
        vh[i, 0] = v[i, 0] + 0.5 * dt * minv[i] * force[i, 0] * free
        vh[i, 1] = v[i, 1] + 0.5 * dt * (minv[i] * force[i, 1] - gravity) * free
        xfree[i, 0] = x[i, 0] + dt * vh[i, 0] * free
        xfree[i, 1] = x[i, 1] + dt * vh[i, 1] * free
    if d >= 0:
        xfree[d, 0] = drive[step + 1, 0]
        xfree[d, 1] = drive[step + 1, 1]
    if has_floor:
        for i in range(N1):
            was_on[i] = on[i]
            on[i] = on[i] or (minv[i] > 0.0 and xfree[i, 1] < floor_y)
    iters = _position_stage(minv, floor_y, has_floor, h, W, xn, xfree, d0, total, on, lam, lower, diag, upper, rhs,
                            cp, dp, step, ptol)
    if iters == -1:
        return PROJECTION_FAILED, 0, 0.0
    if iters == -2:
        return ACTIVE_SET_FAILED, 0, 0.0
    for i in range(N1):  # the floor's impulse over the position stage, on the nodes it holds
        if on[i] and minv[i] > 0.0:
            dy = (total[i] * d0[i, 1] if i < n else 0.0) - (total[i - 1] * d0[i - 1, 1] if i > 0 else 0.0)
            impulse[i] += mass[i] * max(floor_y - xfree[i, 1] - minv[i] * dy, 0.0) / dt
    # a landing step (a node newly held) is balanced for energy: its start (the joints' energy
    # with it), while x and v are still the step's, and the work of the loads (constant) and of the drive
    landing, e_start, work = False, 0.0, 0.0
    for i in range(N1):
        landing = landing or (on[i] and not was_on[i])
    if landing:
        e_start = _free_energy(x, v, minv, mass, gravity) + joint_energy_at(x, joint_k, lock, lock_k)
        if d >= 0:
            work = _drive_work(d, d0, total, dt, drive[step + 1] - drive[step])
        for i in range(N1):
            if minv[i] > 0.0:
                work += load[i, 0] * (xn[i, 0] - x[i, 0]) + load[i, 1] * (xn[i, 1] - x[i, 1])
    # second half kick, then the velocity constraints at the new positions
    applied_forces(load, joint_k, lock, lock_k, h, xn, force)
    for i in range(N1):
        free = minv[i] > 0.0
        vx = (xn[i, 0] - x[i, 0]) / dt + 0.5 * dt * minv[i] * force[i, 0] * free
        vy = (xn[i, 1] - x[i, 1]) / dt + 0.5 * dt * (minv[i] * force[i, 1] - gravity) * free
        if on[i]:
            impulse[i] += mass[i] * abs(vy)
            vy = 0.0
        v[i, 0] = vx
        v[i, 1] = vy
    for i in range(N1):
        x[i, 0] = xn[i, 0]
        x[i, 1] = xn[i, 1]
    if d >= 0:
        v[d, 0] = (drive[step + 1, 0] - drive[step, 0]) / dt
        v[d, 1] = (drive[step + 1, 1] - drive[step, 1]) / dt
    unit_links(x, e, length)
    for k in range(n):
        ex, ey = e[k, 0], e[k, 1]
        diag[k] = wdot(W, k, ex, ey, ex, ey) + wdot(W, k + 1, ex, ey, ex, ey)
        lower[k] = -wdot(W, k, ex, ey, e[k - 1, 0], e[k - 1, 1]) if k > 0 else 0.0
        upper[k] = -wdot(W, k + 1, ex, ey, e[k + 1, 0], e[k + 1, 1]) if k < n - 1 else 0.0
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
    de = 0.0
    if landing:
        # an inelastic landing: the energy it removes (from the landing nodes and, through the
        # links' jerk, from their neighbours) is what the step's energy balance misses; on
        # other steps the floor does no work (a resting node's reaction only cancels gravity)
        if d >= 0:
            work += _drive_work(d, e, mu, dt, drive[step + 1] - drive[step])  # its velocity stage
        de = e_start + work - _free_energy(x, v, minv, mass, gravity) - joint_energy_at(x, joint_k, lock, lock_k)
    for k in range(n):
        link_impulse[k] = total[k] * h / dt + mu[k]
    return OK, iters, de


@njit(cache=True)
def rattle_run(model: Model, inputs: Inputs, data: Data, rec: Records, dt, n_steps, record_every):
    """As :func:`._moreau.moreau_run`, with RATTLE's steps (no discs)."""
    # the structures are unpacked here, once a run, and the steps take plain arrays: a structure
    # held in a variable or passed on costs a reference count of each of its arrays at every use
    minv, mass, gravity, h, load = model.minv, model.mass, model.gravity, model.h, model.load
    joint_k, lock, lock_k = model.joint_k, model.lock, model.lock_k
    has_floor, floor_y, d, drive = model.has_floor, model.floor_y, model.drive_index, inputs.drive
    x, v, W, impulse, force = data.x, data.v, data.nodes.W, data.nodes.impulse, data.nodes.force
    d0, xn, xfree, vh, total, mu, on, was_on, link_impulse = data.rattle
    e, length, lam = data.links.e, data.links.length, data.links.lam
    lower, diag, upper, rhs, cp, dp, _ = data.solver
    n = x.shape[0] - 1
    if has_floor:
        for i in range(n + 1):
            on[i] = minv[i] > 0.0 and x[i, 1] <= floor_y + LENGTH_TOL * h * n
    loss = 0.0
    iters = 0
    r = 0
    for step in range(n_steps):
        status, it, de = rattle_step(x, v, minv, mass, gravity, h, load, joint_k, lock, lock_k, has_floor, floor_y, d,
                                     drive, W, impulse, force, d0, xn, xfree, vh, total, mu, on, was_on, link_impulse,
                                     e, length, lam, lower, diag, upper, rhs, cp, dp, step, dt)
        if status != OK:
            return status, step, 0
        iters = max(iters, it)
        loss += de
        if (step + 1) % record_every == 0:
            if not record(rec, r, x, v, link_impulse, dt, impulse, loss, iters):
                return NONFINITE, step, 0
            iters = 0
            r += 1
    return OK, n_steps, 0
