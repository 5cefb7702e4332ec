"""The joints between links (bending stiffness and a lock angle): their stiffness, the time step
they allow, the stiff joint that models the lock in RATTLE, and the turning angles phi_i of a
chain's positions (:func:`turning_angles`, (..., N+1, 2) -> (..., N-1)) with the joints' energy.

Bending.  A chain of links h with bending stiffness B has joints of stiffness k = B/h
(``moving_string.joint_bending_stiffness``, B = k h).  Linearised about a straight chain, the
nodes' transverse displacements y_i (masses m = mu h, half at the ends) carry the energy
(k/2) sum phi_i^2 with phi_i = (y_{i+1} - 2 y_i + y_{i-1})/h, so m y'' = -(k/h^2) D^T D y with D
the second difference.  The largest eigenvalue of D^T D is (2 - 2 cos(pi))^2 = 16 (the sawtooth;
the half masses at free ends do not raise it, and the links, the floor and pins, which only
remove freedom, cannot raise it either), so the highest bending mode has

    omega_max = 4 sqrt(k/(m h^2)) = 4 sqrt(B/mu) / h^2.

Both steppers kick with the joints' force explicitly (symplectic Euler in Moreau-Jean, velocity
Verlet in RATTLE), stable for omega dt < 2: :func:`time_step_limit` is dt_max = h^2/(2 sqrt(B/mu)),
quartering as the links halve.

The lock.  Moreau-Jean holds |phi_i| <= ``lock_angle`` as a unilateral constraint
(:mod:`._locks`), which does not limit the step.  RATTLE's position stage does not hold it: there
a joint beyond the lock engages a one-sided stiff joint of stiffness k_lock (:mod:`._forces`), a
penalty, not a constraint.  Its stiffness is
the largest the step resolves with margin, k + k_lock = mu h^3/(16 dt^2) (omega dt = 1, half the
stability limit), so a joint held against the lock by a moment M overshoots it by
(M - k phi_lock)/(k + k_lock), of order M dt^2/(mu h^3), and one that runs into the lock at angular
speed w overshoots by about w/omega = w dt.  With a lock the bending must leave it room,
k <= (k + k_lock)/4: dt <= h^2/(8 sqrt(B/mu)) (RATTLE with a lock; Moreau-Jean keeps h^2/(2 sqrt(B/mu))).
"""

from __future__ import annotations

import math

from ._forces import joint_energy, turning_angles

__all__ = ["highest_frequency", "joint_energy", "joint_stiffness", "lock_stiffness", "time_step_limit",
           "turning_angles"]

#: omega_max h^2 / sqrt(B/mu): the highest bending mode of a chain of links h (sqrt of 16)
MODE_CONSTANT = 4.0
#: omega dt of the stiff joint at the lock (the explicit kick is stable below 2)
LOCK_OMEGA_DT = 1.0
#: with a lock, the bending's omega dt at most this, so the lock is at least 3 times stiffer than it
LOCK_BENDING_OMEGA_DT = 0.5 * LOCK_OMEGA_DT


def joint_stiffness(bending_stiffness: float, h: float) -> float:
    """k = B/h."""
    return bending_stiffness / h


def highest_frequency(bending_stiffness: float, mass_per_length: float, h: float) -> float:
    """omega_max = 4 sqrt(B/mu)/h^2 of the highest bending mode."""
    return MODE_CONSTANT * math.sqrt(bending_stiffness / mass_per_length) / h**2


def time_step_limit(bending_stiffness: float, mass_per_length: float, h: float, locked: bool) -> float:
    """The largest dt the explicit joints allow: 2/omega_max (h^2/(2 sqrt(B/mu))), or with a lock
    LOCK_BENDING_OMEGA_DT/omega_max (h^2/(8 sqrt(B/mu))); inf without bending."""
    if bending_stiffness <= 0.0:
        return math.inf
    w = highest_frequency(bending_stiffness, mass_per_length, h)
    return (LOCK_BENDING_OMEGA_DT if locked else 2.0) / w


def lock_stiffness(bending_stiffness: float, mass_per_length: float, h: float, dt: float) -> float:
    """k_lock = mu h^3/(16 dt^2) - B/h: the stiff joint beyond the lock, its total stiffness at
    omega dt = LOCK_OMEGA_DT."""
    total = LOCK_OMEGA_DT**2 * mass_per_length * h**3 / (MODE_CONSTANT**2 * dt**2)
    return total - joint_stiffness(bending_stiffness, h)
