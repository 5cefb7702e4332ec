"""Figures of appendix C, drawn from the results files only."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..provenance import read_csv
from .common import f_colors, plt, save

FIGURES = {
    "peel_force": "Peel force F/(b Gamma) against the peel angle: left, Kendall's elastic law for several "
    "stiffnesses E d/Gamma and the inextensible Rivlin-Kendall law "
    "(kendall_comparison_equation, dashed), which diverges like 2/theta^2; right, the "
    "inextensible law with tape inertia for several kinetic parameters rho_A V^2/Gamma.",
    "kendall_gap": "Relative gap of the inextensible law above Kendall's, against E d/Gamma, at several "
    "angles, with its asymptote 1/(2 (E d/Gamma)(1 - cos theta)^2) (dotted).",
    "wave_speed": "At a given pull, the adhesion energy a steady peel can overcome, Gamma b/F = "
    "(1 - beta^2)(1 - cos theta), against the peel speed over the transverse wave speed of "
    "the peeled arm; beyond beta = 1 (shaded) no steady peel with Gamma > 0 exists.",
}


def plot_all(curves_csv, gap_csv, wave_csv, outdir) -> list[Path]:
    outdir = Path(outdir)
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
    made.append(save(fig, outdir / "peel_force.png"))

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
    made.append(save(fig, outdir / "kendall_gap.png"))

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
    made.append(save(fig, outdir / "wave_speed.png"))
    return made
