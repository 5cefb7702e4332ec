"""Figures of appendix B, drawn from the results files only."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np

from replicate.infra.provenance import read_csv, read_json

from .common import f_colors, plt, save


def _histories(paths):
    out = {}
    for p in paths:
        cols, _units, prov = read_csv(p)
        out[float(prov["f"])] = (cols, prov)
    return dict(sorted(out.items()))


def plot_all(
    summary_csv, curve_csv, history_csvs, pareto_csv, choice_json, figures: Mapping[str, str | Path]
) -> list[Path]:
    """Every figure of the scene, each to ``figures[name]``, from the results files given."""
    hist = _histories(history_csvs)
    colors = f_colors(hist)
    summ, _, _ = read_csv(summary_csv)
    made = []

    # tip drop against time
    fig, ax = plt.subplots(figsize=(5, 3.4))
    for f, (c, prov) in hist.items():
        L, g = prov["config"]["length"], prov["config"]["gravity"]
        tt = c["t"] / np.sqrt(L / g)
        ax.plot(tt, c["tip_drop"] / L, color=colors[f], label=f"f = {f:g}")
    tt = np.linspace(0, np.sqrt(2.0), 200)
    ax.plot(tt, tt**2 / 2, "k--", lw=1, label="free fall")
    ax.set(xlabel=r"$t/\sqrt{l/g}$", ylabel="tip drop $x/l$", ylim=(0, 1.02))
    ax.legend()
    made.append(save(fig, figures["tip_drop"]))

    # tip speed and acceleration
    fig, axs = plt.subplots(2, 2, figsize=(7, 5.2))
    for f, (c, prov) in hist.items():
        L, g = prov["config"]["length"], prov["config"]["gravity"]
        x = c["tip_drop"] / L
        rem = 2 * c["falling_length"] / L
        v = c["tip_speed"] / np.sqrt(g * L)
        a = c["tip_acceleration"] / g
        kw = {"color": colors[f], "label": f"f = {f:g}"}
        axs[0, 0].plot(x, v, **kw)
        axs[1, 0].plot(x, a, **kw)
        axs[0, 1].loglog(rem, v, **kw)
        axs[1, 1].loglog(rem, a, **kw)
    axs[0, 0].set(ylabel=r"tip speed $/\sqrt{gl}$", yscale="log")
    axs[1, 0].set(xlabel="tip drop $x/l$", ylabel="tip acceleration $/g$", yscale="log")
    axs[1, 1].set(xlabel="remaining length $(l - x)/l$")
    for ax in axs[:, 1]:
        ax.invert_xaxis()
    axs[0, 0].legend()
    made.append(save(fig, figures["tip_kinematics"]))

    # support force
    fig, axs = plt.subplots(1, 2, figsize=(7, 3.2))
    for f, (c, _) in hist.items():
        x = c["tip_drop"] / hist[f][1]["config"]["length"]
        rem = 2 * c["falling_length"] / hist[f][1]["config"]["length"]
        axs[0].semilogy(x, c["support_force_over_weight"], color=colors[f], label=f"f = {f:g}")
        axs[1].loglog(rem, c["support_force_over_weight"], color=colors[f])
    xx = np.linspace(0, 1, 50)
    axs[0].semilogy(xx, (1 + 3 * xx) / 2, "k--", lw=1, label=r"$(l + 3x)/2l$ (f = 1)")
    axs[0].set(xlabel="tip drop $x/l$", ylabel=r"$\sigma(0)/\mu g l$")
    axs[1].set(xlabel="remaining length $(l - x)/l$")
    axs[1].invert_xaxis()
    axs[0].legend()
    made.append(save(fig, figures["support_force"]))

    # fall time against f
    curve, _, _ = read_csv(curve_csv)
    fig, axs = plt.subplots(1, 2, figsize=(7, 3))
    axs[0].plot(curve["f"], curve["fall_time"], "k-", lw=1, label="closed form")
    axs[0].plot(summ["f"], summ["fall_time"], "o", color="C3", label="solved")
    axs[0].set(xlabel="f", ylabel=r"fall time $/\sqrt{l/g}$")
    axs[0].legend()
    axs[1].plot(curve["f"], curve["fall_time_freefall_ratio"], "k-", lw=1)
    axs[1].plot(summ["f"], summ["fall_time_freefall_ratio"], "o", color="C3")
    axs[1].set(xlabel="f", ylabel="fall time / free-fall time")
    made.append(save(fig, figures["fall_time"]))

    # energy budget
    fig, axs = plt.subplots(1, 3, figsize=(9, 3))
    for f, (c, prov) in hist.items():
        cfg = prov["config"]
        En = cfg["mass_per_length"] * cfg["gravity"] * cfg["length"] ** 2
        tt = c["t"] / np.sqrt(cfg["length"] / cfg["gravity"])
        axs[0].plot(tt, c["kinetic_energy"] / En, color=colors[f], label=f"f = {f:g}")
        axs[1].plot(tt, -c["dissipated_energy"] / En, color=colors[f])
        axs[2].semilogy(tt, np.maximum(c["energy_budget_residual"], 1e-18), color=colors[f])
    axs[0].set(xlabel=r"$t/\sqrt{l/g}$", ylabel=r"kinetic energy $/\mu g l^2$")
    axs[1].set(xlabel=r"$t/\sqrt{l/g}$", ylabel=r"dissipated $-W/\mu g l^2$")
    axs[2].set(xlabel=r"$t/\sqrt{l/g}$", ylabel=r"$|KE + PE - W - E_0|/|E_0|$", ylim=(1e-18, 1e-10))
    axs[0].legend()
    made.append(save(fig, figures["energy"]))

    # Pareto
    par, _, _ = read_csv(pareto_csv)
    choice = read_json(choice_json)
    fig, ax = plt.subplots(figsize=(6, 4))
    rows = list(zip(par["route"], par["rtol"], par["error"], par["wall_time_s"], strict=True))
    groups = {}
    for route, rtol, err, wall in rows:
        if np.isfinite(err):
            groups.setdefault(route, {}).setdefault(rtol if np.isfinite(rtol) else None, []).append(
                (err, wall)
            )
    markers = {"ivp": "o", "regularized": "s"}
    for i, (route, by_tol) in enumerate(sorted(groups.items())):
        pts = sorted(
            ((max(e for e, _ in v), np.mean([w for _, w in v])) for v in by_tol.values()),
            key=lambda p: p[1],
        )
        e, w = zip(*pts, strict=True)
        if route == choice["default_route"]:
            ax.loglog(w, e, "*", ms=14, color="crimson", label=f"{route} (default)", zorder=5)
        else:
            ax.loglog(
                w,
                e,
                marker=markers.get(route.split(":")[0], "^"),
                ms=4,
                lw=1,
                color=f"C{i % 10}",
                label=route,
            )
    for name, tol in choice["tolerances"].items():
        ax.axhline(tol, color="grey", lw=0.8, ls=":")
        ax.annotate(name, (ax.get_xlim()[0], tol), fontsize=7, color="grey", va="bottom")
    ax.set(xlabel="wall time per solve (s)", ylabel="worst error over f (fall time, history)")
    ax.xaxis.set_minor_formatter(plt.NullFormatter())
    ax.legend(fontsize=6, ncol=2, loc="lower right")
    made.append(save(fig, figures["pareto"]))
    return made
