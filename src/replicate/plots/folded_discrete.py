"""Figures of the discrete folded chain, drawn from results/folded_discrete/fall.csv only."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np

from ..provenance import read_csv
from .common import plt, save, ticks_at


def plot_all(fall_csv, figures: Mapping[str, str | Path]) -> list[Path]:
    """t(0.9 L) over free fall, and the effective f, against N for each scheme, dt and gap; the
    continuum's f = 0 and f = 1 values (from the file's provenance) as lines."""
    cols, _, prov = read_csv(fall_csv)
    fig, axs = plt.subplots(1, 2, figsize=(8.5, 3.4))
    schemes, dts, gaps = (sorted(set(cols[k])) for k in ("scheme", "dt", "gap"))
    markers = dict(zip(schemes, "os^", strict=False))
    cmap = plt.get_cmap("viridis")
    for si, scheme in enumerate(schemes):
        for di, dt in enumerate(dts):
            for gap in gaps:
                m = (np.array(cols["scheme"]) == scheme) & (cols["dt"] == dt) & (cols["gap"] == gap)
                m &= np.isfinite(cols["t09_over_freefall"])
                if not m.any():
                    continue
                style = {"marker": markers[scheme], "ms": 4, "color": cmap(0.85 * di / max(len(dts) - 1, 1)),
                         "ls": "-" if si == 0 else "--"}
                label = f"{scheme}, dt {dt:g}" + (f", gap {gap:g}" if len(gaps) > 1 else "")
                axs[0].semilogx(cols["N"][m], cols["t09_over_freefall"][m], label=label, **style)
                pos = m & (cols["f_effective"] > 0)
                axs[1].loglog(cols["N"][pos], cols["f_effective"][pos], **style)
    for f, ls in ((0.0, ":"), (1.0, "-.")):
        axs[0].axhline(prov[f"continuum_f{f:g}"], color="k", lw=0.8, ls=ls, label=f"continuum f = {f:g}")
    axs[0].set(xlabel="links N", ylabel="t(0.9 L) / free fall")
    axs[1].set(xlabel="links N", ylabel="effective f")
    for ax in axs:
        ticks_at(ax, cols["N"])
    axs[0].legend(fontsize=6)
    return [save(fig, figures["fall"])]
