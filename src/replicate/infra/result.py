"""A solver's result: a dict whose keys read as attributes too, in the style of scipy's
``OptimizeResult`` (``success``, ``message``, ``status`` and the partial results a solve kept).

The package's own, so that a module returning one need not import ``scipy.optimize`` (about half
a CPU-second at the start of every workflow job).  Keys and attributes are one namespace:
``r.t is r["t"]``, ``r.new = 1`` sets the key ``"new"``; a missing one raises AttributeError
(as attribute) or KeyError (as key).  It pickles and compares as a dict.
"""

from __future__ import annotations

import numpy as np

FIRST = ("message", "success", "status")  # shown first by the repr, then the rest in key order


class Result(dict):
    """A dict with attribute access and a readable repr (one key a line, arrays abbreviated)."""

    def __getattr__(self, name: str):
        try:
            return self[name]
        except KeyError as e:
            raise AttributeError(name) from e

    __setattr__ = dict.__setitem__
    __delattr__ = dict.__delitem__

    def __dir__(self):
        return list(self.keys())

    def __repr__(self) -> str:
        if not self:
            return f"{type(self).__name__}()"
        return _formatted(self, 0)


def _formatted(value, indent: int) -> str:
    """``value`` as text whose lines after the first start ``indent`` columns in: a dict one key a
    line (keys right-aligned; FIRST first), an array at most 12 elements shown."""
    if isinstance(value, dict) and value:
        keys = sorted(value, key=lambda k: FIRST.index(k) if k in FIRST else len(FIRST))
        width = max(len(str(k)) for k in keys) + (1 if indent == 0 else 0)
        return ("\n" + " " * indent).join(
            f"{str(k).rjust(width)}: {_formatted(value[k], indent + width + 2)}" for k in keys)
    with np.printoptions(linewidth=max(76 - indent, 20), edgeitems=2, threshold=12):
        text = str(value)
    first, *rest = text.split("\n")
    return "\n".join([first] + [" " * indent + line if line else "" for line in rest])
