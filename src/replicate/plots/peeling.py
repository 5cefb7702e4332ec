"""Figures of appendix C, drawn from the results files only."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np

from replicate.infra.provenance import read_csv

from .common import f_colors, plt, save


def plot_all(curves_csv, gap_csv, wave_csv, figures: Mapping[str, str | Path]) -> list[Path]:
    """Every figure of the scene, each to ``figures[name]``, from the results files given."""
    made = []
    c, _, _ = read_csv(curves_csv)
    model = np.array(c["model"])
    value = np.array(c["value"], dtype=float)
    fig, axs = plt.subplots(1, 2, figsize=(8, 3.4), sharey=True)
    riv = model == "rivlin"
    for ax in axs:
        ax.loglog(c["theta"][riv], c["force"][riv], "k--", lw=1.2, label="Rivlin-Kendall (inextensible)")
    for name, ax, label in (
        ("kendall", axs[0], "E d/Gamma = {:g}"),
        ("inertial", axs[1], "rho_A V^2/Gamma = {:g}"),
    ):
        vals = sorted(set(value[model == name]))
        col = f_colors(vals)
        for v in vals:
            m = (model == name) & (value == v)
            ax.loglog(c["theta"][m], c["force"][m], color=col[v], label=label.format(v))
        ax.set(xlabel=r"peel angle $\theta$ (rad)")
        ax.legend(fontsize=7)
    axs[0].set(ylabel=r"$F/(b\Gamma)$")
    made.append(save(fig, figures["peel_force"]))

    g, _, _ = read_csv(gap_csv)
    fig, ax = plt.subplots(figsize=(5, 3.4))
    angles = sorted(set(g["theta"]))
    col = f_colors(angles)
    for th in angles:
        m = g["theta"] == th
        ax.loglog(g["stiffness"][m], g["gap"][m], color=col[th], label=rf"$\theta$ = {th:.3g}")
        ax.loglog(g["stiffness"][m], g["gap_asymptotic"][m], ":", color=col[th])
    ax.set(xlabel=r"$E d/\Gamma$", ylabel=r"$F_\mathrm{Rivlin}/F_\mathrm{Kendall} - 1$")
    ax.legend(fontsize=7)
    made.append(save(fig, figures["kendall_gap"]))

    w, _, _ = read_csv(wave_csv)
    fig, ax = plt.subplots(figsize=(5, 3.4))
    adm = np.array([str(x) == "True" for x in w["admissible"]])
    angles = sorted(set(w["theta"]))
    col = f_colors(angles)
    for th in angles:
        m = (w["theta"] == th) & adm
        ax.plot(w["beta"][m], w["adhesion_over_pull"][m], color=col[th], label=rf"$\theta$ = {th:.3g}")
    ax.axvspan(1.0, max(w["beta"]), color="grey", alpha=0.25, label="inadmissible")
    ax.set(
        xlabel=r"$\beta = |\partial_t s_0| / \sqrt{\sigma^+/\mu}$", ylabel=r"$\Gamma b / F$", ylim=(0, None)
    )
    ax.legend(fontsize=7)
    made.append(save(fig, figures["wave_speed"]))
    return made
