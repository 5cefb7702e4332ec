"""Shared plotting set-up: a non-interactive backend and one style for every figure."""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.ticker import FixedLocator, FuncFormatter, NullFormatter

plt.rcParams.update(
    {
        "figure.dpi": 110,
        "savefig.dpi": 130,
        "font.size": 9,
        "axes.grid": True,
        "grid.alpha": 0.3,
        "legend.fontsize": 8,
        "figure.constrained_layout.use": True,
    }
)


def save(fig, path: str | Path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, metadata={"Software": None})
    plt.close(fig)
    return path


def f_colors(values):
    cmap = plt.get_cmap("viridis")
    vals = sorted(values)
    n = max(len(vals) - 1, 1)
    return {v: cmap(0.9 * i / n) for i, v in enumerate(vals)}


def describe(figures: Mapping[str, str | Path], rule: str, inputs) -> list[Path]:
    """Beside each figure ``name.png``, ``name.json``: the rule that drew it and the files it read
    (the book's caption names them from here)."""
    sources = sorted({str(p) for p in inputs if not str(p).endswith(".py")})  # the code is not a source
    out = []
    for name, png in figures.items():
        if not str(png).endswith(".png"):
            continue
        meta = Path(png).with_suffix(".json")
        record = {"figure": name, "rule": rule, "file": str(png), "inputs": sources}
        meta.write_text(json.dumps(record, indent=1) + "\n", encoding="utf-8")
        out.append(meta)
    return out


def ticks_at(ax, values):
    """Major x ticks at the values run (a series of N or dt spans a decade or two), no minor labels."""
    vals = sorted(set(float(v) for v in values))
    ax.xaxis.set_major_locator(FixedLocator(vals))
    ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:.3g}"))
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.tick_params(axis="x", labelrotation=30)
