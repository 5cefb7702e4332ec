"""Figure of the engine comparison, drawn from results/benchmarks/peers.csv only."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np

from replicate.infra.provenance import read_csv

from .common import plt, save


def plot_all(peers_csv, figures: Mapping[str, str | Path]) -> list[Path]:
    """Error of t(0.9 L) against the wall time to simulate it, per engine, scheme and N."""
    cols, _, _ = read_csv(peers_csv)
    fig, ax = plt.subplots(figsize=(5.6, 3.8))
    engine, scheme = np.array(cols["engine"]), np.array(cols["scheme"])
    for e, s in sorted(set(zip(engine, scheme, strict=True))):
        for n in sorted(set(cols["N"])):
            m = (engine == e) & (scheme == s) & (cols["N"] == n) & np.isfinite(cols["rel_error"])
            m &= cols["rel_error"] > 0
            if m.any():
                ax.loglog(cols["cost_to_t09_s"][m], cols["rel_error"][m], "o-" if e == "replicate" else "s--", ms=4,
                          label=f"{e} {s}, N = {n:.0f}")
    ax.axhline(1e-4, color="k", lw=0.8, ls=":", label="1e-4")
    ax.set(xlabel="wall time to t(0.9 L) (s)", ylabel="relative error of t(0.9 L)")
    ax.legend(fontsize=6)
    return [save(fig, figures["peers"])]
