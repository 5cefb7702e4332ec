"""Figures of section VI, drawn from the results files only."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np
from matplotlib.colors import ListedColormap

from replicate.infra.provenance import read_csv

from .common import plt, save


def plot_all(diagrams_csv, sign_csv, map_csv, cat_csv, low_csv, figures: Mapping[str, str | Path]) -> list[Path]:
    """Every figure of the scene, each to ``figures[name]``, from the results files given."""
    made = []
    d, _, _ = read_csv(diagrams_csv)
    fig, axs = plt.subplots(1, 2, figsize=(8, 3.4))
    for ax, kind, title in ((axs[0], "impact", "impact"), (axs[1], "pickup", "pick-up")):
        ax.fill_between([-2.2, 2.2], -2.2, 0, color="grey", alpha=0.25, lw=0)
        ax.axhline(0, color="k", lw=1.5)
        ax.annotate("", xy=(0, 0.9), xytext=(0, 0), arrowprops={"arrowstyle": "->", "color": "crimson"})
        ax.text(0.05, 0.75, "P", color="crimson")
        idx = [i for i, k in enumerate(d["kind"]) if k == kind]
        for j, i in enumerate(idx):
            col = f"C{j}"
            for x, y in (("tm_x", "tm_y"), ("tp_x", "tp_y")):
                ax.annotate(
                    "",
                    xy=(d[x][i], d[y][i]),
                    xytext=(0, 0),
                    arrowprops={"arrowstyle": "->", "color": col, "lw": 0.8, "alpha": 0.7},
                )
            ok = str(d["admissible"][i]) == "True"
            ax.annotate(
                "",
                xy=(d["sum_x"][i], d["sum_y"][i]),
                xytext=(0, 0),
                arrowprops={"arrowstyle": "-|>", "color": col, "lw": 2.2},
            )
            ax.text(
                d["sum_x"][i] * 1.05,
                d["sum_y"][i] * 1.05 + 0.05,
                rf"$\theta$={np.degrees(d['theta'][i]):.0f}°" + ("" if ok else " ✗"),
                color=col,
                fontsize=7,
            )
        ax.set(xlim=(-2.2, 2.2), ylim=(-2.2, 2.2), aspect="equal", title=title)
        ax.grid(False)
    made.append(save(fig, figures["diagrams"]))

    s, _, _ = read_csv(sign_csv)
    fig, axs = plt.subplots(1, 2, figsize=(8, 3.6))
    for ax, kind, title in ((axs[0], "impact", "impact"), (axs[1], "pickup", "pick-up")):
        m = np.array([k == kind for k in s["kind"]])
        am, ap, pr = s["alpha_minus"][m], s["alpha_plus"][m], s["P_dot_sum_over_p"][m]
        n = round(np.sqrt(m.sum()))
        A = am.reshape(n, n)
        B = ap.reshape(n, n)
        ax.contourf(
            np.degrees(A),
            np.degrees(B),
            (pr.reshape(n, n) <= 1e-12).astype(float),
            levels=[-0.5, 0.5, 1.5],
            colors=["white", "lightgrey"],
        )
        allowed = np.array([str(x) == "True" for x in s["allowed"]])[m]
        ax.plot(np.degrees(am[allowed]), np.degrees(ap[allowed]), "k.", ms=1.5)
        ax.set(
            xlabel=r"$\alpha^-$ (deg)",
            ylabel=r"$\alpha^+$ (deg)",
            title=title,
            xticks=range(0, 361, 90),
            yticks=range(0, 361, 90),
        )
    made.append(save(fig, figures["sign_map"]))

    k, _, _ = read_csv(map_csv)
    cmap = ListedColormap(["#f4d3d3", "#b9e0b9", "#f0a8a8", "#6b6bd6"])
    fig, axs = plt.subplots(1, 2, figsize=(8, 3.4), sharey=True)
    for ax, kind, title in ((axs[0], "impact", "impact"), (axs[1], "pickup", "pick-up")):
        m = np.array([x == kind for x in k["kind"]])
        th, r, cl = k["theta"][m], k["speed_ratio"][m], k["class"][m]
        nt = len(set(th))
        TH, R, CL = (a.reshape(nt, -1) for a in (th, r, cl))
        ax.pcolormesh(np.degrees(TH), R, CL, cmap=cmap, vmin=-0.5, vmax=3.5, shading="nearest")
        E = np.abs(k["E"][m]).reshape(nt, -1)
        cs = ax.contour(np.degrees(TH), R, E, levels=[0.1, 0.5, 1, 2, 4], colors="k", linewidths=0.6)
        ax.clabel(cs, fontsize=6, fmt="|E|=%g")
        ax.set(xlabel=r"free-side angle $\theta$ (deg)", title=title)
    axs[0].set(ylabel=r"$|\partial_t s_0| / \sqrt{\sigma_f/\mu}$")
    handles = [plt.Rectangle((0, 0), 1, 1, color=cmap(i)) for i in range(4)]
    fig.legend(
        handles,
        ["no reaction (p < 0)", "kink admissible", "reaction injects energy (E > 0)", "P = 0"],
        loc="outside lower center",
        ncol=4,
        fontsize=7,
    )
    made.append(save(fig, figures["kink_map"]))

    c, _, _ = read_csv(cat_csv)
    fig, ax = plt.subplots(figsize=(5, 3.6))
    nh = len(set(c["height"]))
    H, C, RA = (np.asarray(a, dtype=float).reshape(nh, -1) for a in (c["height"], c["flow_speed"], c["ratio"]))
    pc = ax.pcolormesh(H, C, np.log10(RA), shading="nearest", cmap="viridis")
    fig.colorbar(pc, ax=ax, label=r"$\log_{10}\,|\partial_t s_0| / \sqrt{\sigma^-/\mu}$")
    ax.set(xscale="log", yscale="log", xlabel=r"apex height / span", ylabel=r"flow speed $c/\sqrt{g w}$")
    made.append(save(fig, figures["catenary_criterion"]))

    lo, _, _ = read_csv(low_csv)
    fig, ax = plt.subplots(figsize=(5, 3.4))
    ax.semilogx(lo["a_over_h"], lo["critical_speed"], "k-")
    ax.fill_between(
        lo["a_over_h"],
        0,
        lo["critical_speed"],
        color="#b9e0b9",
        alpha=0.6,
        label="criterion fails: smooth touchdown",
    )
    ax.fill_between(
        lo["a_over_h"],
        lo["critical_speed"],
        1.2 * max(lo["critical_speed"]),
        color="#f4d3d3",
        alpha=0.6,
        label="criterion holds: kink",
    )
    ax.set(
        xlabel=r"$a/h = H/(\mu g h)$",
        ylabel=r"lowering speed $\dot h/\sqrt{g h}$",
        ylim=(0, 1.2 * max(lo["critical_speed"])),
    )
    ax.legend(fontsize=7, loc="upper left")
    made.append(save(fig, figures["lowering"]))
    return made
