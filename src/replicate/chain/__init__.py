"""A discrete inextensible chain in a vertical plane, with unilateral contacts, O(N) per step.

The model and the state are apart: a frozen :class:`ChainModel` (links, masses, floor, discs,
pins, drive, loads; :mod:`.model`) and a :class:`ChainState` (x, v, t).  :func:`simulate`
(:mod:`.engine`) steps a model from a state and returns a :class:`ChainResult` with its
``final_state``; a run continues only from a state passed back explicitly.
"""

from .engine import ChainResult, simulate
from .model import ChainError, ChainModel, ChainState, Disc, Floor

__all__ = ["ChainError", "ChainModel", "ChainResult", "ChainState", "Disc", "Floor", "simulate"]
