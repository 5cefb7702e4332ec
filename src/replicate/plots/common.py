"""Shared plotting set-up: a non-interactive backend and one style for every figure."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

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
