"""Figures of the touchdown scenes (lowering, vibration), drawn from results/lowering/ and
results/vibration/ only."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np

from replicate.infra.provenance import read_csv, read_json

from .common import animate, plt, reaction_arrow, read_frames, save

ARROW = 0.3  # length per unit force (mu g a) of the reaction arrows


def plot_all(inputs, figures: Mapping[str, str | Path], lowering_gif, vibration_gif) -> list[Path]:
    low, _, _ = read_csv(inputs.lowering)
    low_sum = read_json(inputs.lowering_summary)
    vib, _, _ = read_csv(inputs.vibration)
    vib_sum = read_json(inputs.vibration_summary)
    out = [_lowering(low, low_sum, figures["lowering"]), _vibration(vib, vib_sum, figures["vibration"]),
           _pareto([read_json(p) for p in inputs.lowering_runs], low_sum, [read_json(p) for p in inputs.vibration_runs],
                   figures["pareto"])]
    for name, series_csv, frames_csv, gif in (
        ("lowering", inputs.lowering_series, inputs.lowering_frames, lowering_gif),
        ("vibration", inputs.vibration_series, inputs.vibration_frames, vibration_gif),
    ):
        s, _, _ = read_csv(series_csv)
        t, x, y = read_frames(frames_csv)
        xlim = (float(np.nanmin(x[:, 0])) - 0.1, float(np.nanmax(x[:, -1])) + 0.1)
        ylim = (-0.15, float(np.nanmax(y)) + 0.1)
        out.append(_snapshots(t, x, y, s, xlim, ylim, name, figures[f"{name}_snapshots"]))

        def decorate(ax, k, s=s, t=t):
            i = int(np.argmin(np.abs(s["t"] - t[k])))
            near = abs(s["t"][i] - t[k]) < 1e-9
            return reaction_arrow(ax, s["touchdown_x"][i], s["force"][i], ARROW) if near else []

        out.append(animate(t, x, y, gif, xlim, ylim, decorate))
    return out


def _lowering(c, summary, path):
    """Touchdown jump, criterion and floor force against the lowering speed, per N (at dt_fixed),
    with the quasi-static threshold and the measured ones."""
    dt = summary["provenance"]["config"]["dt_fixed"]
    fig, axs = plt.subplots(1, 3, figsize=(9.6, 3.2))
    for n in sorted(set(c["N"])):
        m = (c["N"] == n) & (c["dt"] == dt)
        axs[0].plot(c["speed"][m], c["jump_deg"][m], "o-", ms=3, label=f"N = {int(n)}")
        axs[1].plot(c["speed"][m], c["criterion"][m], "o-", ms=3)
        axs[2].plot(c["speed"][m], c["force"][m], "o-", ms=3)
    fin = summary["finest"]
    m = (c["N"] == fin["N"]) & (c["dt"] == dt)
    axs[2].plot(c["speed"][m], c["force_predicted"][m], "k:", label=r"$-(\sigma^- - \mu \dot s_0^2)\sin\theta$")
    for ax in axs:
        ax.axvline(summary["predicted_critical_speed"], color="k", lw=0.8, ls="--", label="quasi-static V_c")
        if fin["criterion_threshold"] is not None:
            ax.axvline(fin["criterion_threshold"], color="C3", lw=0.8, ls=":", label="measured threshold")
        ax.set_xlabel("lowering speed V / sqrt(g a)")
    axs[1].axhline(1.0, color="0.5", lw=0.8)
    axs[0].set_ylabel("touchdown tangent jump (deg)")
    axs[1].set_ylabel(r"$|\dot s_0| / \sqrt{\sigma^-/\mu}$")
    axs[2].set_ylabel("floor force at touchdown (μ g a)")
    axs[0].legend(fontsize=7)
    axs[2].legend(fontsize=7)
    return save(fig, path)


def _vibration(c, summary, path):
    """Per phase of the fairlead's motion (finest N): its vertical speed, the touchdown's jump,
    floor force and criterion."""
    fin = summary["finest"]
    m = (c["N"] == fin["N"]) & (c["dt"] == fin["dt"])
    fig, axs = plt.subplots(2, 2, figsize=(8.0, 5.0), sharex=True)
    ph = c["phase_deg"][m]
    axs[0, 0].plot(ph, c["fairlead_vy"][m], "o-", ms=3)
    axs[0, 0].set_ylabel("fairlead vy (sqrt(g a))")
    axs[0, 1].plot(ph, c["jump_deg"][m], "o-", ms=3)
    axs[0, 1].set_ylabel("touchdown tangent jump (deg)")
    axs[1, 0].plot(ph, c["force"][m], "o-", ms=3, label="measured")
    axs[1, 0].plot(ph, c["force_predicted"][m], "k:", label="projection_momentum")
    axs[1, 0].set_ylabel("floor force at touchdown (μ g a)")
    axs[1, 0].legend(fontsize=7)
    axs[1, 1].plot(ph, c["criterion"][m], "o-", ms=3)
    axs[1, 1].axhline(1.0, color="0.5", lw=0.8)
    axs[1, 1].set_ylabel(r"$|\dot s_0| / \sqrt{\sigma^-/\mu}$ (gaps: slack)")
    for ax in axs[1]:
        ax.set_xlabel(r"phase of $h_0 - A \sin\omega t$ (deg)")
    return save(fig, path)


def _snapshots(t, x, y, s, xlim, ylim, name, path):
    """Six frames of the shown run with the touchdown's floor reaction as an arrow."""
    picks = np.linspace(0.15 * (t.size - 1), t.size - 1, 6).round().astype(int)
    fig, axs = plt.subplots(3, 2, figsize=(8.0, 5.4), sharex=True, sharey=True)
    for label, ax, k in zip("abcdef", axs.ravel(), picks, strict=True):
        ax.plot(x[k], y[k], "-", lw=1.2)
        ax.axhline(0.0, color="0.4", lw=0.8)
        i = int(np.argmin(np.abs(s["t"] - t[k])))
        reaction_arrow(ax, s["touchdown_x"][i], s["force"][i], ARROW)
        ax.set(xlim=xlim, ylim=ylim, aspect="equal")
        ax.text(0.02, 0.85, f"({label}) t = {t[k]:.2f}, jump {s['jump_deg'][i]:.0f}°", transform=ax.transAxes,
                fontsize=8)
    fig.suptitle(name, fontsize=9)
    return save(fig, path)


def _pareto(low_runs, low_sum, vib_runs, path):
    """Cost of each run against the change of its headline from the finest run's: the lowering
    threshold (all speeds of one (N, dt)) and the vibrated line's downward jump."""
    fig, axs = plt.subplots(1, 2, figsize=(8.4, 3.2))
    ref = low_sum["finest"]["criterion_threshold"]
    for t in low_sum["thresholds"]:
        run = next(r for r in low_runs if r["rows"][0]["N"] == t["N"] and r["rows"][0]["dt"] == t["dt"])
        wall = sum(c["wall_time_s"] for c in run["cost"])
        if t["criterion_threshold"] is not None and ref is not None:
            err = abs(t["criterion_threshold"] - ref) or 1e-6
            axs[0].scatter(wall, err, s=18, color="C0")
            axs[0].annotate(f"N {t['N']}, dt {t['dt']:g}", (wall, err), fontsize=6, xytext=(3, 2),
                            textcoords="offset points")
    axs[0].set(xscale="log", yscale="log", xlabel="wall time (s)", ylabel="|threshold - finest| (sqrt(g a))",
               title="lowering")
    fin = max((r for r in vib_runs), key=lambda r: (r["N"], -r["dt"]))
    for r in vib_runs:
        err = abs(r["parts"]["down"]["jump_deg"] - fin["parts"]["down"]["jump_deg"]) or 1e-6
        axs[1].scatter(r["cost"]["wall_time_s"], err, s=18, color="C1")
        axs[1].annotate(f"N {r['N']}, dt {r['dt']:g}", (r["cost"]["wall_time_s"], err), fontsize=6, xytext=(3, 2),
                        textcoords="offset points")
    axs[1].set(xscale="log", yscale="log", xlabel="wall time (s)", ylabel="|downward jump - finest| (deg)",
               title="vibration")
    return save(fig, path)
