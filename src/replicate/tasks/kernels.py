"""Workflow task: compile the discrete chain's stepping kernels once, before any job steps a chain.

Numba keeps the compiled kernels in its cache beside their modules; a job that starts before the
cache exists compiles them itself (about a minute of CPU), so on a fresh tree every chain job
launched at the start would pay for it.  This task runs each method once on a four-link chain and
records how long that took: a compile, or a load from the cache.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from replicate.chain import ChainModel, simulate
from replicate.infra.provenance import provenance, write_json

METHODS = {"rattle": "rigid", "moreau": "string"}  # each stepping loop, with links it takes


def compile_kernels(out_json: str | Path) -> dict:
    """Step a four-link pinned chain with each method (compiling its kernel, or loading it from
    numba's cache); write and return the seconds each took."""
    start = time.perf_counter()
    seconds = {}
    for method, links in METHODS.items():
        model = ChainModel(4, links=links).with_pin(0)
        x0 = np.column_stack([np.linspace(0.0, model.length, 5), np.zeros(5)])
        t = time.perf_counter()
        r = simulate(model, model.state(x0), 0.05, 1e-2, method=method)
        if not r.success:
            raise RuntimeError(f"the {method} kernel did not step a four-link chain: {r.message}")
        seconds[method] = time.perf_counter() - t
    data = {"seconds": seconds, "units": {"seconds": "s (wall time of a compile, or of a load from numba's cache)"}}
    write_json(out_json, data, provenance({"methods": sorted(METHODS)}, time.perf_counter() - start))
    return data
