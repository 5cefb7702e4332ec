"""Figures of the discrete folded chain, drawn from results/folded_discrete/fall.csv only."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np

from replicate.infra.provenance import read_csv, read_json

from .common import animate, plt, read_frames, save, ticks_at


def plot_all(fall_csv, frames_csv, shown_json, figures: Mapping[str, str | Path], animation_gif,
             gap_csv=None) -> list[Path]:
    """The fall against N (see :func:`_fall`), snapshots and an animation of one release, the
    Pareto figure (:func:`_pareto`) and, from ``gap_csv``, the offset against the gap (:func:`_gap`)."""
    t, x, y = read_frames(frames_csv)
    shown = read_json(shown_json)["row"]
    title = f"{shown['scheme']}, N = {shown['N']}, gap {shown['gap']:g} L, dt {shown['dt']:g}"
    out = [_fall(fall_csv, figures["fall"]), _snapshots(t, x, y, title, figures["snapshots"]),
           _pareto(fall_csv, figures["pareto"])]
    lim = (float(np.nanmin(x)) - 0.05, float(np.nanmax(x)) + 0.05)
    out.append(animate(t, x, y, animation_gif, lim, (-1.05, 0.05), frames=50, fps=10, size=(2.6, 4.2)))
    if gap_csv is not None:
        out.append(_gap(gap_csv, figures["gap"]))
    return out


def _gap(gap_csv, path) -> Path:
    """The offset of t(0.9 L)/t_ff below the f = 0 continuum, extrapolated in N, against the gap
    (log-log; open markers: not resolved, left out of the fit), with the fit a gap^p, the fit in
    the derived orders and the derived estimate of the leading term (all from the file)."""
    cols, _, prov = read_csv(gap_csv)
    gap, off, err = cols["gap"], -cols["offset_extrapolated"], cols["offset_error"]
    fit = np.array([str(v) == "True" for v in cols["in_fit"]])
    fig, ax = plt.subplots(figsize=(4.8, 3.6))
    ok = np.isfinite(off) & (off > 0)
    ax.errorbar(gap[ok & fit], off[ok & fit], yerr=err[ok & fit], fmt="o", ms=5, capsize=3, label="RATTLE, N -> inf")
    if (ok & ~fit).any():
        ax.errorbar(gap[ok & ~fit], off[ok & ~fit], yerr=np.minimum(err[ok & ~fit], 0.9 * off[ok & ~fit]), fmt="o",
                    mfc="none", ms=5, capsize=3, color="C0", label="not resolved in N")
    fin = np.isfinite(cols["offset_finest"]) & (cols["offset_finest"] < 0)
    ax.loglog(gap[fin], -cols["offset_finest"][fin], "x", color="0.5", ms=4, label="finest N")
    grid = np.geomspace(gap.min(), gap.max(), 50)
    if prov.get("fit_a") is not None:
        ax.loglog(grid, -prov["fit_a"] * grid ** prov["fit_p"], "-", color="C0", lw=1,
                  label=f"fit {-prov['fit_a']:.3g} gap^{prov['fit_p']:.2f}")
    if prov.get("fit_leading") is not None:
        p1, p2 = prov["predicted_order"], prov["next_order"]
        ax.loglog(grid, -(prov["fit_leading"] * grid**p1 + prov["fit_next"] * grid**p2), ":", color="k", lw=1,
                  label=f"fit {-prov['fit_leading']:.3g} gap^{p1:g} + {-prov['fit_next']:.3g} gap^{p2:g}")
    ax.loglog(gap, -cols["predicted_offset"], "--", color="C3", lw=1,
              label=f"release transient (order {prov['predicted_order']:g})")
    ax.set(xlabel="gap / L", ylabel="f = 0 value minus t(0.9 L)/t_ff")
    ax.legend(fontsize=7)
    return save(fig, path)


def _snapshots(t, x, y, title, path):
    """Six frames of the release, from rest to past the whip."""
    picks = np.linspace(0, t.size - 1, 6).round().astype(int)
    fig, axs = plt.subplots(1, 6, figsize=(8.4, 3.6), sharey=True)
    for ax, k in zip(axs, picks, strict=True):
        ax.plot(x[k], y[k], "-", lw=1.0)
        ax.plot(x[k, 0], y[k, 0], "k^", ms=5)
        ax.set(xlim=(float(np.nanmin(x)) - 0.05, float(np.nanmax(x)) + 0.05), ylim=(-1.05, 0.05), aspect="equal",
               title=f"t = {t[k]:.2f}")
        ax.set_xticks([])
    axs[0].set_ylabel("y / L")
    fig.suptitle(title, fontsize=9)
    return save(fig, path)


def _fall(fall_csv, path) -> Path:
    """t(0.9 L) over free fall, the effective f, and the support force against the continuum, against N
    for each scheme, dt and gap; the continuum's f = 0 and f = 1 values (from the file's provenance)."""
    cols, _, prov = read_csv(fall_csv)
    fig, axs = plt.subplots(1, 3, figsize=(10.5, 3.4))
    schemes, dts, gaps = (sorted(set(cols[k])) for k in ("scheme", "dt", "gap"))
    markers = dict(zip(schemes, "os^", strict=False))
    cmap = plt.get_cmap("viridis")
    for si, scheme in enumerate(schemes):
        for di, dt in enumerate(dts):
            for gap in gaps:
                m = (np.array(cols["scheme"]) == scheme) & (cols["dt"] == dt) & (cols["gap"] == gap)
                m &= np.isfinite(cols["t09_over_freefall"])
                if not m.any():
                    continue
                style = {"marker": markers[scheme], "ms": 4, "color": cmap(0.85 * di / max(len(dts) - 1, 1)),
                         "ls": "-" if si == 0 else "--"}
                label = f"{scheme}, dt {dt:g}" + (f", gap {gap:g}" if len(gaps) > 1 else "")
                axs[0].semilogx(cols["N"][m], cols["t09_over_freefall"][m], label=label, **style)
                pos = m & (cols["f_effective"] > 0)
                axs[1].loglog(cols["N"][pos], cols["f_effective"][pos], **style)
                sup = m & np.isfinite(cols["support_rel_diff_f0"])
                axs[2].loglog(cols["N"][sup], cols["support_rel_diff_f0"][sup], **style)
    for f, ls in ((0.0, ":"), (1.0, "-.")):
        axs[0].axhline(prov[f"continuum_f{f:g}"], color="k", lw=0.8, ls=ls, label=f"continuum f = {f:g}")
    axs[0].set(xlabel="links N", ylabel="t(0.9 L) / free fall")
    axs[1].set(xlabel="links N", ylabel="effective f")
    axs[2].set(xlabel="links N", ylabel="support force vs continuum f = 0 (worst rel.)")
    for ax in axs:
        ticks_at(ax, cols["N"])
    axs[0].legend(fontsize=6)
    return save(fig, path)


def _pareto(fall_csv, path) -> Path:
    """Speed against accuracy: each release's distance from the energy-conserving continuum,
    |t(0.9 L) - t_f=0| / t_f=0 and the support force's worst relative difference from f = 0,
    against its wall time, by scheme and N; the cheapest runs that no other beats on both are joined."""
    cols, _, prov = read_csv(fall_csv)
    ref = prov["continuum_f0"]
    fig, axs = plt.subplots(1, 2, figsize=(9.0, 3.4))
    schemes, ns = sorted(set(cols["scheme"])), sorted(set(cols["N"]))
    cmap = plt.get_cmap("viridis")
    errors = (np.abs(cols["t09_over_freefall"] - ref) / ref, cols["support_rel_diff_f0"])
    labels = ("t(0.9 L) vs continuum f = 0 (rel.)", "support force vs continuum f = 0 (worst rel.)")
    for ax, err, label in zip(axs, errors, labels, strict=True):
        for scheme, marker in zip(schemes, "os^", strict=False):
            for ni, n in enumerate(ns):
                m = (np.array(cols["scheme"]) == scheme) & (cols["N"] == n) & np.isfinite(err) & (err > 0)
                if m.any():
                    ax.loglog(cols["wall_time_s"][m], err[m], marker, ms=4, ls="none",
                              color=cmap(0.85 * ni / max(len(ns) - 1, 1)), label=f"{scheme}, N = {n:g}")
            m = (np.array(cols["scheme"]) == scheme) & np.isfinite(err) & (err > 0)
            order = np.argsort(cols["wall_time_s"][m])
            w, e = cols["wall_time_s"][m][order], err[m][order]
            front = e <= np.minimum.accumulate(e)
            ax.loglog(w[front], e[front], "-", color="0.4", lw=0.8)
        ax.set(xlabel="wall time of the release (s)", ylabel=label)
    axs[0].legend(fontsize=6, ncol=2)
    return save(fig, path)
