"""The chain's linear algebra: the symmetric tridiagonal link operator and its solve, O(N).

Link k joins nodes k and k+1; its impulse lam_k >= 0 (tension) acts as +lam_k e_k on node k and
-lam_k e_k on node k+1.  A node's generalized inverse mass is W_i = minv_i (I - n n^T) with one
contact normal n (zero with two), stored as (xx, xy, yy).  The link operator
A_kk = e_k.(W_k + W_k+1) e_k, A_k,k+1 = -e_k.W_k+1 e_k+1 maps link impulses to the links'
extension rates.
"""

from __future__ import annotations

import numpy as np
from numba import njit

COMPLIANCE = 1e-10  # relative compliance on the diagonal of the link solve
DEGENERATE_TOL = 1e-14  # a link whose ends are immobile along it to this is not solved for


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
def set_projector(W, i, m, count, nx, ny):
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
def wdot(W, i, ax, ay, bx, by):
    """a^T W_i b."""
    return ax * (W[i, 0] * bx + W[i, 1] * by) + ay * (W[i, 1] * bx + W[i, 2] * by)


@njit(cache=True)
def velocity(W, base, f, i):
    """Velocity of node i after the link impulses f: b_i + W_i f_i."""
    return (
        base[i, 0] + W[i, 0] * f[i, 0] + W[i, 1] * f[i, 1],
        base[i, 1] + W[i, 1] * f[i, 0] + W[i, 2] * f[i, 1],
    )


@njit(cache=True)
def assemble(e, W, active, lower, diag, upper, degen):
    """The link operator A on the active links (the bands of :class:`._data.Solver`); rows of
    inactive links are the identity, and so are those of degenerate links (both ends immobile
    along them), flagged in ``degen``."""
    n = e.shape[0]
    for k in range(n):
        degen[k] = False
        if not active[k]:
            lower[k] = 0.0
            upper[k] = 0.0
            diag[k] = 1.0
            continue
        ex, ey = e[k, 0], e[k, 1]
        diag[k] = wdot(W, k, ex, ey, ex, ey) + wdot(W, k + 1, ex, ey, ex, ey)
        lower[k] = -wdot(W, k, ex, ey, e[k - 1, 0], e[k - 1, 1]) if k > 0 and active[k - 1] else 0.0
        upper[k] = -wdot(W, k + 1, ex, ey, e[k + 1, 0], e[k + 1, 1]) if k < n - 1 and active[k + 1] else 0.0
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
    """The links' unit vectors and lengths at positions x (a link of zero length points down)."""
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
def solve_dense(S, b, idx, na, p):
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
