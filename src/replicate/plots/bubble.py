"""Figures of the chain bubble, drawn from results/bubble/ only (runs' series and frames, the
table of kinks and the summary)."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np

from replicate.chain_scenes import bubble
from replicate.infra.provenance import read_csv, read_json

from .common import animate, plt, reaction_arrow, read_frames, save, ticks_at

ARROW = 0.05  # length per unit force (mu c^2) of the reaction arrows


def _blade(ax, prov_scene, t):
    """The blade's disc at time t, placed by the scene written in the series' provenance."""
    sc = bubble.BubbleScene(**prov_scene)
    if t >= sc.t_withdraw + sc.withdraw_time:
        return []
    (xc, yc), = sc.blade_centre(np.array([t]))
    return [ax.add_patch(plt.Circle((xc, yc), sc.blade_radius, color="0.5", alpha=0.6, zorder=0))]


def plot_all(kinks_csv, summary_json, series_csvs, frames_csv, shown_csv, figures: Mapping[str, str | Path],
             animation_gif) -> list[Path]:
    cols, _, _ = read_csv(kinks_csv)
    summary = read_json(summary_json)
    shown, _, prov = read_csv(shown_csv)
    scene = prov["config"]["scene"]
    t_f, x_f, y_f = read_frames(frames_csv)
    out = [_snapshots(t_f, x_f, y_f, shown, scene, figures["snapshots"]),
           _history(shown, scene, figures["history"]),
           _convergence(cols, summary, figures["convergence"]),
           _pareto(cols, summary, figures["pareto"])]
    xlim = (float(np.nanmin(shown["impact_x"])) - 0.15, 0.15)

    def decorate(ax, k):
        arts = _blade(ax, scene, t_f[k])
        i = int(np.argmin(np.abs(shown["t"] - t_f[k])))
        if abs(shown["t"][i] - t_f[k]) < 1e-9:
            arts += reaction_arrow(ax, shown["impact_x"][i], shown["impact_force"][i], ARROW)
        return arts

    out.append(animate(t_f, x_f, y_f, animation_gif, xlim, (-0.03, 0.13), decorate))
    return out


def _snapshots(t, x, y, shown, scene, path):
    """Frames like the paper's stills: with the blade, then after it has withdrawn, with the floor
    reaction at the impact point drawn as an arrow."""
    t_w = scene["t_withdraw"] + scene["withdraw_time"]
    times = [0.5 * scene["t_withdraw"], scene["blade_window"][1] - 0.05, t_w + 0.1, t_w + 0.25, t_w + 0.4,
             scene["free_window"][1]]
    fig, axs = plt.subplots(len(times), 1, figsize=(6.4, 1.15 * len(times)), sharex=True)
    xlim = (float(np.nanmin(shown["impact_x"])) - 0.15, 0.15)
    for label, ax, tt in zip("abcdef", axs, times, strict=False):
        k = int(np.argmin(np.abs(t - tt)))
        ax.plot(x[k], y[k], "-", lw=1.2)
        ax.axhline(0.0, color="0.4", lw=0.8)
        _blade(ax, scene, t[k])
        i = int(np.argmin(np.abs(shown["t"] - t[k])))
        reaction_arrow(ax, shown["impact_x"][i], shown["impact_force"][i], ARROW)
        ax.set(xlim=xlim, ylim=(-0.03, 0.13), aspect="equal")
        ax.text(0.01, 0.8, f"({label}) t = {t[k]:.2f}", transform=ax.transAxes, fontsize=8)
    axs[-1].set_xlabel("x  (c²/g)")
    return save(fig, path)


def _history(s, scene, path):
    """The tangent jumps at both contact points and the impact force against time, with the
    force projection_momentum predicts from the measured sigma-, s0' and theta."""
    fig, axs = plt.subplots(2, 1, figsize=(6.4, 4.4), sharex=True)
    axs[0].plot(s["t"], s["pickup_jump_deg"], ".", ms=2, label="pick-up")
    axs[0].plot(s["t"], s["impact_jump_deg"], ".", ms=2, label="impact")
    axs[1].plot(s["t"], s["impact_force"], ".", ms=2, label="impact: floor reaction measured")
    axs[1].plot(s["t"], s["impact_force_predicted"], ".", ms=2, label=r"$-(\sigma^- - \mu \dot s_0^2)\sin\theta$")
    for ax in axs:
        ax.axvspan(*scene["blade_window"], color="0.85", zorder=0)
        ax.axvspan(*scene["free_window"], color="#dbe9f6", zorder=0)
        ax.axvline(scene["t_withdraw"], color="k", lw=0.8, ls=":")
        ax.legend(loc="upper left")
    axs[0].set(ylabel="tangent jump (deg)", ylim=(-5, 95))
    axs[1].set(ylabel="P·N  (μc²)", xlabel="t  (c/g)", ylim=(-0.1, 1.0))
    return save(fig, path)


def _convergence(cols, summary, path):
    """Against N (at dt_fixed): left, the phase means of both jumps, with the flank angle
    acos(1 - b/r); right, their bend lengths, with a kink's h/4 (narrowing at order 1)."""
    fig, axs = plt.subplots(1, 2, figsize=(9.6, 3.6))
    dt = summary["provenance"]["config"]["dt_fixed"]
    length = summary["provenance"]["config"]["scene"]["length"]
    for phase, ls in (("blade", "-"), ("free", "--")):
        m = (np.array(cols["phase"]) == phase) & (cols["dt"] == dt)
        for side, mk in (("pickup", "o"), ("impact", "s")):
            label = f"{side}, {phase} phase"
            axs[0].semilogx(cols["N"][m], cols[f"{side}_jump_deg"][m], ls=ls, marker=mk, ms=4, label=label)
            axs[1].loglog(cols["N"][m], cols[f"{side}_bend"][m], ls=ls, marker=mk, ms=4, label=label)
    axs[0].axhline(summary["flank_angle_deg"], color="k", lw=0.8, ls=":", label="blade flank acos(1 - b/r)")
    n = np.unique(cols["N"])
    axs[1].loglog(n, length / n / 4, color="k", lw=0.8, ls=":", label="a kink: h/4")
    for ax in axs:
        ticks_at(ax, cols["N"])
        ax.set(xlabel="links N")
        ax.legend(fontsize=7)
    axs[0].set(ylabel="tangent jump over the window (deg)")
    axs[1].set(ylabel="bend length (c²/g)")
    fig.tight_layout()
    return save(fig, path)


def _pareto(cols, summary, path):
    """Error of the blade-phase pick-up angle against the flank angle (an exact value), against
    the run's wall time, every (N, dt)."""
    fig, ax = plt.subplots(figsize=(5.0, 3.4))
    m = np.array(cols["phase"]) == "blade"
    err = np.abs(cols["blade_pickup_error_deg"][m])
    sc = ax.scatter(cols["wall_time_s"][m], err, c=np.log10(cols["dt"][m]), cmap="viridis", s=18)
    for n, w, e in zip(cols["N"][m], cols["wall_time_s"][m], err, strict=True):
        ax.annotate(f"{int(n)}", (w, e), fontsize=6, xytext=(3, 2), textcoords="offset points")
    tol = summary["provenance"]["config"]["thresholds"]["blade_pickup_tolerance_deg"]
    ax.axhline(tol, color="k", lw=0.8, ls=":", label=f"tolerance {tol:g}°")
    ax.set(xscale="log", yscale="log", xlabel="wall time of the run (s)",
           ylabel="|pick-up angle - flank angle| (deg)")
    fig.colorbar(sc, ax=ax, label="log10 dt")
    ax.legend()
    return save(fig, path)
