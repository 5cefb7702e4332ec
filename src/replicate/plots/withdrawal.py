"""Figures of the bubble's withdrawal study, drawn from results/bubble/ only (withdrawal.json and
the runs' JSON): the pick-up's turn width against N per withdrawal time, against the bending
stiffness with the predicted widths, and the plateau against the time since the blade has gone."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np

from replicate.infra.provenance import read_json

from .common import plt, save


def _width_vs_n(ax, summary: dict):
    for i, (tau, s) in enumerate(summary["ideal"].items()):
        ns = sorted(s["turn_width"]["by_n"], key=float)
        w = [s["turn_width"]["by_n"][n] for n in ns]
        ax.loglog([float(n) for n in ns], w, "o-", color=f"C{i}", label=f"free, tau = {tau} c/g")
        d = [s["predicted_dispersive_width"]["by_n"][n] for n in ns]
        ax.loglog([float(n) for n in ns], d, ":", color=f"C{i}")
    fixed = summary["fixed"]
    ns = sorted(fixed["blade_turn_width"]["by_n"], key=float)
    ax.loglog([float(n) for n in ns], [fixed["blade_turn_width"]["by_n"][n] for n in ns], "ks--",
              label="blade in place")
    n = np.array([float(x) for x in ns])
    ax.loglog(n, 0.4 * 4.5 / n, "k-", lw=0.6, label="0.4 h (a kink in one link)")
    ax.set_xlabel("N (links)")
    ax.set_ylabel("pick-up turn width, 10-90 % (c²/g)")
    ax.set_title("dotted: Airy width of the links' dispersion (this project's)", fontsize=8)
    ax.legend(fontsize=7)


def _width_vs_b(ax, summary: dict):
    cases = [c for c in summary["stiff"] if c["bending_stiffness"] > 0]
    b = [c["bending_stiffness"] for c in cases]
    w = [c["turn_width"]["finest"] for c in cases]
    ax.loglog(b, [x if x is not None else np.nan for x in w], "o-", color="C0", label="measured (finest N)")
    for key, style, label in (("layer", "s--", "ln 9 x discrete layer length"),
                              ("dispersive", "^:", "Airy width (bending + links)")):
        p = [c["predictions_finest"]["width"][key] for c in cases]
        ax.loglog(b, [x if x is not None else np.nan for x in p], style, color="0.4", label=label)
    ideal = summary["fixed"]["turn_width"]["finest"]
    if ideal:
        ax.axhline(ideal, color="k", lw=0.6, label="B = 0 (finest N)")
    ax.set_xlabel("bending stiffness B (μ c⁴/g)")
    ax.set_ylabel("pick-up turn width (c²/g)")
    ax.legend(fontsize=7)


def _plateau_vs_time(ax, runs: list[dict]):
    for r in runs:
        s = r["series"]
        t = np.array(s["since"], float)
        p = np.degrees(np.array([np.nan if v is None else v for v in s["plateau"]], float))
        stiff = r["bending_stiffness"] > 0 or r["lock_radius"]
        case = (f", R = {r['lock_radius']:g}" if r["lock_radius"] else
                f", B = {r['bending_stiffness']:g}" if r["bending_stiffness"] > 0 else "")
        ax.plot(t, p, "--" if stiff else "-", lw=0.8, label=f"tau = {r['withdraw_time']:g}, N = {r['N']}{case}")
    ax.axvline(0.0, color="0.5", lw=0.6)
    ax.axhline(0.0, color="0.5", lw=0.6)
    ax.set_xlabel("time since the blade has gone (c/g)")
    ax.set_ylabel("pick-up plateau angle (deg)")
    ax.legend(fontsize=6, ncol=2)


def plot_all(summary_json, run_jsons, figures: Mapping[str, str | Path]) -> list[Path]:
    summary = read_json(summary_json)
    runs = sorted((read_json(p) for p in run_jsons), key=lambda r: (r["withdraw_time"], r["N"], -r["dt"]))
    ideal = [r for r in runs if r["bending_stiffness"] == 0 and not r["lock_radius"]]
    shown = []  # per withdrawal time, the ideal chain's finest run (the finest N, then the finest dt)
    for tau in sorted({r["withdraw_time"] for r in ideal}):
        at = [r for r in ideal if r["withdraw_time"] == tau]
        shown.append(max(at, key=lambda r: (r["N"], -r["dt"])))
    for case in sorted({(r["bending_stiffness"], r["lock_radius"] or 0.0) for r in runs} - {(0.0, 0.0)}):
        at = [r for r in runs if (r["bending_stiffness"], r["lock_radius"] or 0.0) == case]
        shown.append(max(at, key=lambda r: (r["N"], -r["dt"])))  # dashed: each stiffer chain's finest run
    out = []
    for name, draw, arg in (("withdrawal_width", _width_vs_n, summary), ("withdrawal_stiffness", _width_vs_b, summary),
                            ("withdrawal_plateau", _plateau_vs_time, shown)):
        fig, ax = plt.subplots(figsize=(5.5, 4))
        draw(ax, arg)
        out.append(save(fig, figures[name]))
    return out
