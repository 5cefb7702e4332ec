"""Figures of the discrete chain, drawn from the results files only."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np

from replicate.infra.provenance import read_csv

from .common import plt, save, ticks_at


def _loglog(ax, x, y, label, **kw):
    ax.loglog(x, y, "o-", ms=3, label=label, **kw)


def plot_all(inputs: Mapping[str, str | Path], figures: Mapping[str, str | Path]) -> list[Path]:
    """Every figure of the scene, each to ``figures[name]``, from the tables named in ``inputs``."""
    made = []
    hn, _, _ = read_csv(inputs["hanging_by_n"])
    hd, _, _ = read_csv(inputs["hanging_by_dt"])
    fig, axs = plt.subplots(1, 2, figsize=(8, 3.3))
    for mode in sorted(set(hn["mode"])):
        m = hn["mode"] == mode
        _loglog(axs[0], hn["n_links"][m], hn["rel_error"][m], f"mode {int(mode)}")
    axs[0].set(xlabel="links N", ylabel="|omega_N - omega| / omega")
    ticks_at(axs[0], hn["n_links"])
    meth = np.array(hd["method"])
    for name in ("rattle", "moreau"):
        m = meth == name
        _loglog(axs[1], hd["dt"][m], hd["rel_error"][m], name)
    axs[1].set(xlabel=r"$\Delta t / \sqrt{L/g}$", ylabel="simulated vs discrete frequency")
    ticks_at(axs[1], hd["dt"])
    for ax in axs:
        ax.legend()
    made.append(save(fig, figures["hanging_modes"]))

    ff, _, _ = read_csv(inputs["falling_force"])
    fn, _, _ = read_csv(inputs["falling_by_n"])
    fd, _, _ = read_csv(inputs["falling_by_dt"])
    fig, axs = plt.subplots(1, 2, figsize=(8, 3.3))
    axs[0].plot(ff["t"], ff["force_ratio"], "o-", ms=3)
    axs[0].axhline(3.0, color="k", ls="--", lw=1, label="3 (continuum)")
    axs[0].set(xlabel=r"$t / \sqrt{L/g}$", ylabel="floor force / weight landed", ylim=(0, 4))
    axs[0].legend()
    _loglog(axs[1], fn["n_links"], fn["impulse_rel_error"], "impulse vs continuum (against N)")
    _loglog(axs[1], fn["n_links"], fn["force_ratio_error"], "force ratio vs 3 (against N)")
    _loglog(axs[1], fd["dt"] * 1e6, fd["top_free_fall_error"], "top vs free fall (against dt x 1e6)")
    axs[1].set(xlabel="N, or dt x 1e6", ylabel="error")
    axs[1].legend(fontsize=6)
    made.append(save(fig, figures["falling"]))

    er, _, _ = read_csv(inputs["energy_run"])
    fig, ax = plt.subplots(figsize=(5, 3.2))
    ax.plot(er["t"], er["rel_energy_error"], lw=0.8)
    ax.set(xlabel=r"$t / \sqrt{L/g}$", ylabel=r"$(E - E_0)/|E_0|$")
    made.append(save(fig, figures["energy"]))

    hb, _, _ = read_csv(inputs["heap_by_n"])
    hdt, _, _ = read_csv(inputs["heap_by_dt"])
    fig, axs = plt.subplots(1, 2, figsize=(8, 3.2))
    _loglog(axs[0], hb["n_links"], hb["impulse_rel_error"], "vs continuum")
    axs[0].set(xlabel="links N", ylabel="relative error of the impulse")
    ticks_at(axs[0], hb["n_links"])
    _loglog(axs[1], hdt["dt"], hdt["impulse_error_vs_discrete"], "vs exact discrete")
    axs[1].set(xlabel=r"$\Delta t / \sqrt{L/g}$")
    ticks_at(axs[1], hdt["dt"])
    for ax in axs:
        ax.legend()
    made.append(save(fig, figures["heap"]))

    b, _, _ = read_csv(inputs["cost"])
    fl = np.array([str(x) == "True" for x in b["floor"]])
    fig, ax = plt.subplots(figsize=(5, 3.4))
    for m, label in ((fl, "floor (all nodes in contact)"), (~fl, "no floor")):
        _loglog(ax, b["n_links"][m], b["s_per_step"][m] * 1e6, label)
    n = np.array([10, 1e4])
    ax.loglog(n, n * 0.1, "k:", lw=1, label="100 ns per link")
    ax.set(xlabel="links N", ylabel="wall time per step (us)")
    ax.legend()
    made.append(save(fig, figures["cost"]))
    return made
