"""Figures of the lowering threshold from rest, drawn from results/lowering/threshold*.

- ``threshold``: the lines' thresholds (kinks, the criterion, slack) against N, dt and the
  protocol's axes (initial height, length, ramp time), with this project's quasi-static estimate;
- ``records``: every measuring record's floor reaction against the criterion
  |s0'|/sqrt(sigma-/mu), with ``reaction_min`` and c = 1 (the test of ``projection_momentum``);
- ``state``: each line's band state against the lowering speed (from the tally): its criterion,
  with c = 1, ``lock_level`` and this project's quasi-static estimate c = V (h + a)/L_s, and the
  smooth-touchdown balance kappa (sigma- - mu s0'^2)/(mu g), 1 where the touchdown is smooth;
- ``laid``: each band's sigma- against the laid part's balance H + mu s0 x0'' (read from the floor
  end's motion), with H alone; and the lock onset across the lengths against this project's
  quasi-static estimate with the laid part's inertia.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np

from replicate.infra.provenance import read_csv, read_json

from .common import plt, save

KEYS = (("threshold", "kinks (reaction)", "o"), ("criterion_threshold", "criterion c > 1", "s"),
        ("slack_threshold", "slack touchdown", "^"), ("lock_onset", "lock onset", "D"))
SHORT = {"initial_height": "h0", "length": "L", "ramp_time": "T", "N": "N", "dt": "dt"}
XLIM, YLIM = (1e-2, 1e2), (1e-5, 10.0)  # the records' criterion and |P.N| drawn within these
AXES = (("N", "N (links)"), ("dt", r"dt / $\sqrt{a/g}$"), ("initial_height", "initial height h0 / a"),
        ("length", "length L / a"), ("ramp_time", r"ramp time / $\sqrt{a/g}$"))


def plot_all(inputs, figures: Mapping[str, str | Path]) -> list[Path]:
    summary = read_json(inputs.summary)
    return [_thresholds(summary, figures["threshold"]), _records(inputs.records, summary, figures["records"]),
            _state(inputs.tally, summary, figures["state"]), _laid(inputs.tally, summary, figures["laid"])]


def _thresholds(s: dict, path) -> Path:
    fig, axs = plt.subplots(1, len(AXES), figsize=(12.5, 3.0), sharey=True)
    for ax, (axis, label) in zip(axs, AXES, strict=True):
        for key, name, marker in KEYS:
            by = s[key]["by_n"] if axis == "N" else s[key]["by_dt"] if axis == "dt" else s[key]["across"][axis]
            pts = sorted((float(x), v) for x, v in by.items() if v is not None)
            if pts:
                ax.plot(*zip(*pts, strict=True), marker + "-", ms=4, label=name)
            elif axis == "N":
                ax.plot([], [], marker, label=f"{name}: none in the grid")
        ax.axhline(s["quasi_static_threshold"], color="k", ls="--", lw=0.8, label="quasi-static estimate")
        ax.set_xlabel(label)
        if axis == "dt":
            ax.set_xscale("log")
            ax.minorticks_off()
            ticks = sorted(float(x) for x in s["criterion_threshold"]["by_dt"])
            ax.set_xticks(ticks, [f"{x:g}" for x in ticks])
    axs[0].set_ylabel(r"lowering speed / $\sqrt{g a}$")
    axs[0].legend(fontsize=7)
    fig.tight_layout()
    return save(fig, path)


def _records(records_csv, s: dict, path) -> Path:
    th = s["provenance"]["config"]["thresholds"]
    fig, ax = plt.subplots(figsize=(5.2, 3.6))
    c, _, _ = read_csv(records_csv)
    crit = np.array([np.nan if v is None else v for v in c["criterion"]], float)
    reac = np.array([np.nan if v is None else v for v in c["reaction"]], float)
    ok = np.isfinite(crit) & np.isfinite(reac)
    x, y = np.clip(crit[ok], *XLIM), np.clip(np.abs(reac[ok]), *YLIM)  # beyond the axes: at their edges
    kinked = y > th["reaction_min"]
    ax.scatter(x[~kinked], y[~kinked], s=3, alpha=0.4, color="C0", label="taut measuring records")
    ax.scatter(x[kinked], y[kinked], s=5, alpha=0.7, color="C3", label="with a reaction (kinked)")
    ax.axvline(1.0, color="k", lw=0.8, label="c = 1")
    ax.axhline(th["reaction_min"], color="C3", lw=0.8, ls="--", label="reaction_min")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(*XLIM)
    ax.set_ylim(*YLIM)
    ax.set_xlabel(r"$|\dot s_0| / \sqrt{\sigma^-/\mu}$")
    ax.set_ylabel(r"$|P\cdot N|$ / $\mu g a$")
    ax.legend(fontsize=7)
    fig.tight_layout()
    return save(fig, path)


def _state(tally_csv, s: dict, path) -> Path:
    cfg = s["provenance"]["config"]
    th = cfg["thresholds"]
    fixed = {**{a: cfg[a]["fixed"] for a in ("initial_height", "length", "ramp_time")}, "N": cfg["n_fixed"],
             "dt": cfg["dt_fixed"]}
    c, _, _ = read_csv(tally_csv)
    band = np.array([r == "band" for r in c["records"]])
    keys = ("initial_height", "length", "ramp_time", "N", "dt")
    lines = sorted({tuple(float(c[k][i]) for k in keys) for i in np.nonzero(band)[0]})
    fig, axs = plt.subplots(1, 2, figsize=(10.0, 3.4))
    for j, line in enumerate(lines):
        rows = [i for i in np.nonzero(band)[0] if tuple(float(c[k][i]) for k in keys) == line]
        rows.sort(key=lambda i: c["speed"][i])
        v = np.array([c["speed"][i] for i in rows], float)
        off = [f"{SHORT[k]} = {x:g}" for k, x in zip(keys, line, strict=True) if x != fixed[k]]
        label = ", ".join(off) or "the fixed line"
        style = dict(marker="o", ms=3, lw=0.9, color=plt.cm.tab20(j % 20), label=label)
        axs[0].plot(v, np.array([c["band_criterion"][i] for i in rows], float), **style)
        axs[1].plot(v, np.array([c["balance"][i] for i in rows], float), **style)
    vq = np.linspace(0.0, max(cfg["speeds"]), 50)
    h = cfg["measure_height"]
    axs[0].plot(vq, vq * (h + 1.0) / np.sqrt(h * (h + 2.0)), "k--", lw=0.8, label="quasi-static estimate")
    axs[0].axhline(1.0, color="k", lw=0.8)
    axs[0].axhline(th["lock_level"], color="k", ls=":", lw=0.8, label="lock_level")
    axs[0].set_ylim(0.0, 1.6)
    axs[0].set_ylabel(r"band's $|\dot s_0| / \sqrt{\sigma^-/\mu}$")
    axs[1].axhline(1.0, color="k", lw=0.8, label="smooth touchdown")
    axs[1].axhline(0.0, color="k", ls=":", lw=0.8)
    axs[1].set_ylim(-0.6, 1.6)
    axs[1].set_ylabel(r"$\kappa(\sigma^- - \mu \dot s_0^2)/\mu g$, band median")
    for ax in axs:
        ax.set_xlabel(r"lowering speed / $\sqrt{g a}$")
    axs[0].legend(fontsize=6, ncol=2)
    fig.tight_layout()
    return save(fig, path)


def _laid(tally_csv, s: dict, path) -> Path:
    cfg = s["provenance"]["config"]
    level = cfg["thresholds"]["lock_level"]
    c, _, _ = read_csv(tally_csv)
    band = np.array([r == "band" for r in c["records"]])
    sig, laid, crit = (np.array(c[k], float)[band] for k in ("band_sigma", "band_sigma_laid", "band_criterion"))
    ok = np.isfinite(sig) & np.isfinite(laid) & np.isfinite(crit)
    below = ok & (crit < level)
    fig, axs = plt.subplots(1, 2, figsize=(10.0, 3.6))
    top = float(np.nanmax(np.concatenate([sig[ok], laid[ok], [1.5]])))
    axs[0].plot([0.0, top], [0.0, top], "k-", lw=0.8, label=r"$\sigma^- = H + \mu s_0 \ddot x_0$")
    axs[0].axhline(1.0, color="k", ls="--", lw=0.8, label=r"$\sigma^- = H$ (massless laid part)")
    axs[0].plot(laid[below], sig[below], "o", ms=3, color="C0", label=f"bands below the lock level ({level:g})")
    axs[0].plot(laid[ok & ~below], sig[ok & ~below], "x", ms=4, color="C3", label="bands at or above it")
    axs[0].set_xlabel(r"$H + \mu s_0 \ddot x_0$ (the floor end's motion) / $\mu g a$")
    axs[0].set_ylabel(r"$\sigma^-$ (the links' impulses) / $\mu g a$")
    axs[0].legend(fontsize=7)
    qs, lock = s["quasi_static_onset"], s["lock_onset"]["across"]["length"]
    ls = sorted(float(k) for k in lock)
    axs[1].plot(ls, [lock[f"{x:g}"] for x in ls], "D-", ms=4, label="lock onset, measured")
    axs[1].plot(ls, [qs["by_length"][f"{x:g}"] for x in ls], "ks--", ms=3, lw=0.9,
                label="quasi-static, with the laid part's inertia (estimate)")
    axs[1].axhline(qs["massless"], color="k", ls=":", lw=0.8, label="quasi-static, massless laid part (estimate)")
    axs[1].set_ylim(min(0.45, *lock.values()) - 0.02, max(qs["by_length"].values()) + 0.1)
    axs[1].set_xlabel("length L / a")
    axs[1].set_ylabel(r"speed at the lock level / $\sqrt{g a}$")
    axs[1].legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    return save(fig, path)
