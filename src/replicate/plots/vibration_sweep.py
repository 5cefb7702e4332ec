"""Figures of the taut vibration sweep, drawn from results/vibration/sweep*.{csv,json} only."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np

from replicate.infra.provenance import read_csv, read_json

from .common import plt, save


def plot_all(inputs, figures: Mapping[str, str | Path]) -> list[Path]:
    table, _, _ = read_csv(inputs.csv)
    records, _, _ = read_csv(inputs.records)
    summary = read_json(inputs.json)
    return [_map(table, summary, figures["vibration_sweep"]), _records(records, summary, figures["vibration_records"])]


def _map(c, summary, path):
    """The forcing plane (omega, A): every run at n_fixed, coloured by its taut fraction, marked by
    its call (kinked: laying records kinked above the config's share), with A omega^2 = g."""
    cfg = summary["provenance"]["config"]
    sel = (np.asarray(c["N"]) == cfg["n_fixed"]) & np.isclose(np.asarray(c["dt"], float), cfg["dt_fixed"])
    om, amp = np.asarray(c["omega"], float)[sel], np.asarray(c["amplitude"], float)[sel]
    taut = np.asarray(c["taut_fraction"], float)[sel]
    kinked = np.asarray(c["down_kinked"])[sel].astype(str) == "True"
    fig, ax = plt.subplots(figsize=(5.2, 4.0))
    w = np.linspace(0.8 * om.min(), 1.1 * om.max(), 200)
    ax.plot(w, 1.0 / w**2, "k-", lw=1, label=r"$A\omega^2 = g$")
    for v in cfg["peak_speeds"]:
        ax.plot(w, v / w, color="0.8", lw=0.6, zorder=0)
    sc = ax.scatter(om[~kinked], amp[~kinked], c=taut[~kinked], vmin=0, vmax=1, cmap="viridis", marker="o", s=60,
                    edgecolor="k", label="smooth laying (criterion test)")
    if kinked.any():
        ax.scatter(om[kinked], amp[kinked], c=taut[kinked], vmin=0, vmax=1, cmap="viridis", marker="X", s=90,
                   edgecolor="k", label="kinked laying")
    frac = np.asarray(c["laying_kinked_fraction"], float)[sel]
    width = np.asarray(c["laying_turn_width"], float)[sel] / (cfg["line"]["length"] / cfg["n_fixed"])
    for o, a, f, wl in zip(om, amp, frac, width, strict=True):
        ax.annotate(f"{f:.0%}, {wl:.1f} h", (o, a), xytext=(6, -10), textcoords="offset points", fontsize=6)
    ctl = summary["control"]
    ax.annotate("control", (ctl["omega"], ctl["amplitude"]), xytext=(-10, 10), textcoords="offset points", fontsize=7)
    fig.colorbar(sc, ax=ax, label="taut fraction of records")
    ax.set_xlabel(r"$\omega\ [\sqrt{g/a}]$")
    ax.set_ylabel(r"$A\ [a]$")
    ax.set_ylim(0, 1.15 * amp.max())
    ax.legend(fontsize=7, loc="upper right")
    ax.set_title(f"N = {cfg['n_fixed']}. Labels: kinked share of the taut laying records,\n"
                 "laying turn width in links h. Grey: A omega constant", fontsize=7)
    return save(fig, path)


def _records(r, summary, path):
    """Every record's floor reaction |P.N| against the criterion |s0'|/sqrt(sigma-/mu), taut records
    by class, with the reaction threshold and the criterion's 1; slack records apart (no criterion)."""
    th = summary["provenance"]["config"]["thresholds"]
    cls = np.asarray(r["class"]).astype(str)
    crit = np.array([np.nan if x is None else x for x in r["criterion"]], float)
    force = np.abs(np.asarray(r["reaction"], float))
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(9.0, 3.6), gridspec_kw={"width_ratios": [3, 1]})
    rest = np.isfinite(crit) & (crit < 1e-3)  # a touchdown at rest: drawn at the axis' left edge
    for name, color in (("taut", "C0"), ("kinked", "C3")):
        m = (cls == name) & np.isfinite(crit)
        ax.scatter(np.maximum(crit[m], 1e-3), np.maximum(force[m], 1e-6), s=4, color=color, alpha=0.5,
                   label=f"{name} ({int(m.sum())}; {int((m & rest).sum())} at rest, left edge)")
    ax.axvline(1.0, color="k", lw=0.8, ls="--", label="criterion = 1 (the paper's)")
    ax.axhline(th["reaction_min"], color="k", lw=0.8, ls=":", label="reaction_min")
    ax.axhline(summary["noise_floor"]["reaction"], color="0.5", lw=0.8, ls="-.", label="noise floor (measured)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(0.8e-3, None)
    ax.set_xlabel(r"$|\dot s_0| / \sqrt{\sigma^-/\mu}$")
    ax.set_ylabel(r"$|P\cdot N|\ [\mu g a]$")
    ax.legend(fontsize=7)
    m = cls == "slack"
    bx.hist(np.maximum(force[m], 1e-6), bins=np.logspace(-6, 1, 30), color="0.5", orientation="horizontal")
    bx.set_yscale("log")
    bx.set_xlabel(f"slack records ({int(m.sum())})")
    bx.set_title("never a kink", fontsize=8)
    return save(fig, path)
