"""The applied forces on the nodes, shared by both steppers: the one place a new force goes.

Gravity (-y, as an acceleration, ``model.gravity``) and the constant loads today.  A force of
the chain's own shape (bending stiffness between links, say) is added in :func:`applied_forces`,
a loop over the links adding its pair of forces to each link's two nodes; both steppers kick with
it (Moreau-Jean once a step, RATTLE in two halves, at the step's start and end positions), and
RATTLE's energy balance of a landing counts its work as the loads'.  A new constraint on the
links (a lock angle) goes into the active sets instead (:mod:`._moreau`'s settle,
:mod:`._rattle`'s position stage).
"""

from __future__ import annotations

from numba import njit


@njit(cache=True)
def applied_forces(load, x, force):
    """``force[i]``: the force on node i at positions x, besides gravity (``load``: the model's
    constant loads; a new force adds the model's arrays it reads to the arguments)."""
    for i in range(force.shape[0]):
        force[i, 0] = load[i, 0]
        force[i, 1] = load[i, 1]
