"""Shared plotting set-up: a non-interactive backend and one style for every figure."""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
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
        if not str(png).endswith((".png", ".gif")):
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
    ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.tick_params(axis="x", labelrotation=30)


def read_frames(frames_csv) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Frames written by ``scenes.contacts.frames_table``: times (n,), x and y (n, nodes)."""
    from replicate.infra.provenance import read_csv

    cols, _, _ = read_csv(frames_csv)
    t = np.unique(cols["t"])
    n = t.size
    return t, np.asarray(cols["x"]).reshape(n, -1), np.asarray(cols["y"]).reshape(n, -1)


def animate(t, x, y, out_gif, xlim, ylim, decorate=None, frames: int = 60, fps: int = 12,
            size: tuple[float, float] = (6.4, 2.4)) -> Path:
    """A GIF (matplotlib's Pillow writer) of the chain at ``frames`` evenly spaced records;
    ``decorate(ax, k)`` draws what a scene adds at record k (a blade, reaction arrows)."""
    from matplotlib.animation import PillowWriter

    picks = np.unique(np.linspace(0, t.size - 1, min(frames, t.size)).round().astype(int))
    fig, ax = plt.subplots(figsize=size)
    ax.set(xlim=xlim, ylim=ylim, aspect="equal", xlabel="x", ylabel="y")
    (line,) = ax.plot([], [], "-", lw=1.2, color="C0")
    ax.axhline(0.0, color="0.4", lw=0.8)
    title = ax.set_title("")
    extra = []

    def draw(i):
        k = picks[i]
        for art in extra:
            art.remove()
        extra.clear()
        line.set_data(x[k], y[k])
        title.set_text(f"t = {t[k]:.2f}")
        if decorate is not None:
            extra.extend(decorate(ax, k) or [])
        return [line, title, *extra]

    draw(0)
    fig.canvas.draw()
    fig.set_layout_engine("none")  # the layout of the first frame, kept: no frame changes the axes' decorations
    out_gif = Path(out_gif)
    out_gif.parent.mkdir(parents=True, exist_ok=True)
    writer = PillowWriter(fps=fps)
    with writer.saving(fig, out_gif, dpi=80):  # one draw per frame (FuncAnimation would draw each twice)
        for i in range(len(picks)):
            draw(i)
            writer.grab_frame()
    plt.close(fig)
    return out_gif


def reaction_arrow(ax, x0, force, scale, color="C3"):
    """An upward arrow at (x0, 0) for a floor reaction ``force`` (drawn only if positive)."""
    if not (np.isfinite(force) and force > 0 and np.isfinite(x0)):
        return []
    return [ax.annotate("", xy=(x0, 0.0), xytext=(x0, -force * scale),
                        arrowprops={"arrowstyle": "->", "color": color, "lw": 1.4})]
