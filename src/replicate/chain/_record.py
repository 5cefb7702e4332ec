"""The record step both steppers share: the state checked finite and written to the records."""

from __future__ import annotations

import numpy as np
from numba import njit

from ._data import Records


@njit(cache=True)
def record(rec: Records, r, x, v, link_impulse, dt, impulse, loss, iters):
    """Write record r: positions, velocities, the tension (the links' impulse over the step, / dt),
    the contact impulse since the last record (then reset), the energy lost so far and the most
    active-set iterations of a step.  Returns False, writing nothing, if x is not finite."""
    for i in range(x.shape[0]):
        if not (np.isfinite(x[i, 0]) and np.isfinite(x[i, 1])):
            return False
    rec.x[r] = x
    rec.v[r] = v
    for k in range(link_impulse.size):
        rec.tension[r, k] = link_impulse[k] / dt
    rec.impulse[r] = impulse
    impulse[:] = 0.0
    rec.loss[r] = loss
    rec.iters[r] = iters
    return True
