"""The applied forces on the nodes, shared by both steppers: the one place a new force goes.

Gravity (-y, as an acceleration) and the constant loads today.  A force of the chain's own shape
(bending stiffness between links, say) goes in :func:`node_force`: node i may read its
neighbours' positions; both steppers kick with it (Moreau-Jean once a step, RATTLE in two
halves), and RATTLE's energy balance of a landing counts its work as the loads'.  A new
constraint on the links (a lock angle) goes into the active sets instead (:mod:`._moreau`'s
settle, :mod:`._rattle`'s position stage).
"""

from __future__ import annotations

from numba import njit

from ._data import Model


@njit(cache=True)
def node_force(model: Model, x, i):
    """The force on node i besides gravity (which is an acceleration, ``model.gravity``)."""
    return model.load[i, 0], model.load[i, 1]
