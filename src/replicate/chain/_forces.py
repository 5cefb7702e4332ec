"""The applied forces on the nodes, shared by both steppers: the one place a new force goes.

Gravity (-y, as an acceleration, ``model.gravity``), the constant loads and the joints between
links.  Both steppers kick with :func:`applied_forces` (Moreau-Jean once a step, RATTLE in two
halves, at the step's start and end positions); RATTLE's energy balance of a landing counts the
loads' work and the joints' energy (:func:`joint_energy`).  A new constraint on the links goes
into the active sets instead (:mod:`._moreau`'s settle, :mod:`._rattle`'s position stage).

The joints.  Node i (0 < i < N) joins links i-1 and i; its turning angle phi_i is the angle from
e_{i-1} to e_i, in (-pi, pi].  A joint carries the moment M_i = M(phi_i),

    M(phi) = k phi + k_lock (|phi| - phi_lock)_+ sign(phi),

k = B/h the bending stiffness B of a continuum on links h (``moving_string.joint_bending_stiffness``),
k_lock the one-sided stiff joint that engages beyond the lock angle (:mod:`.joints`).  Its energy
is k phi^2/2 + k_lock (|phi| - phi_lock)_+^2/2 and its force the exact gradient for links at
their rest length h: link j (nodes j, j+1) carries the shear Q_j = (M_{j+1} - M_j)/h along its
normal n_j = (-e_y, e_x), +Q_j n_j on node j+1 and -Q_j n_j on node j (M_0 = M_N = 0: free ends;
a clamp is two pinned nodes).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True)
def joint_moment(phi, k, lock, k_lock):
    """M(phi): the joint's moment at turning angle phi (``lock`` unused when ``k_lock`` = 0)."""
    m = k * phi
    if k_lock > 0.0:
        if phi > lock:
            m += k_lock * (phi - lock)
        elif phi < -lock:
            m += k_lock * (phi + lock)
    return m


@njit(cache=True)
def joint_forces(x, h, k, lock, k_lock, force):
    """Add the joints' forces at positions x to ``force`` (a loop over the links)."""
    n = x.shape[0] - 1
    m_prev = 0.0  # M at node j, the start of link j
    ux, uy = x[1, 0] - x[0, 0], x[1, 1] - x[0, 1]  # link j
    for j in range(n):
        m_next = 0.0
        if j + 1 < n:
            wx, wy = x[j + 2, 0] - x[j + 1, 0], x[j + 2, 1] - x[j + 1, 1]
            phi = math.atan2(ux * wy - uy * wx, ux * wx + uy * wy)
            m_next = joint_moment(phi, k, lock, k_lock)
        r = math.sqrt(ux * ux + uy * uy)
        if r > 0.0:
            q = (m_next - m_prev) / (h * r)  # the shear over the link's unit normal (-uy, ux)/r
            force[j + 1, 0] -= q * uy
            force[j + 1, 1] += q * ux
            force[j, 0] += q * uy
            force[j, 1] -= q * ux
        m_prev = m_next
        if j + 1 < n:
            ux, uy = wx, wy


@njit(cache=True)
def applied_forces(load, k, lock, k_lock, h, x, force):
    """``force[i]``: the force on node i at positions x, besides gravity: the model's constant
    ``load`` and, if k or k_lock > 0, the joints' (:func:`joint_forces`)."""
    for i in range(force.shape[0]):
        force[i, 0] = load[i, 0]
        force[i, 1] = load[i, 1]
    if k > 0.0 or k_lock > 0.0:
        joint_forces(x, h, k, lock, k_lock, force)


@njit(cache=True)
def joint_energy_at(x, k, lock, k_lock):
    """The joints' elastic energy at positions x (:func:`joint_energy`, compiled; 0 without joints)."""
    if not (k > 0.0 or k_lock > 0.0):
        return 0.0
    e = 0.0
    for i in range(1, x.shape[0] - 1):
        ux, uy = x[i, 0] - x[i - 1, 0], x[i, 1] - x[i - 1, 1]
        wx, wy = x[i + 1, 0] - x[i, 0], x[i + 1, 1] - x[i, 1]
        phi = math.atan2(ux * wy - uy * wx, ux * wx + uy * wy)
        e += 0.5 * k * phi * phi
        over = abs(phi) - lock
        if k_lock > 0.0 and over > 0.0:
            e += 0.5 * k_lock * over * over
    return e


def turning_angles(x: np.ndarray) -> np.ndarray:
    """phi_i, i = 1..N-1, of positions x (..., N+1, 2): the angle from link i-1 to link i."""
    d = np.diff(np.asarray(x, float), axis=-2)
    a, b = d[..., :-1, :], d[..., 1:, :]
    return np.arctan2(a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0], np.einsum("...j,...j->...", a, b))


def joint_energy(x: np.ndarray, k: float, lock: float, k_lock: float) -> np.ndarray:
    """The joints' elastic energy at positions x (..., N+1, 2): sum of k phi^2/2 and
    k_lock (|phi| - lock)_+^2/2."""
    phi = turning_angles(x)
    e = 0.5 * k * phi**2
    if k_lock > 0.0:
        e = e + 0.5 * k_lock * np.maximum(np.abs(phi) - lock, 0.0) ** 2
    return e.sum(axis=-1)
