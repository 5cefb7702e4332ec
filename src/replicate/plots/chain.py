"""Figures of the discrete chain, drawn from the results files only."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..provenance import read_csv
from .common import plt, save

FIGURES = {
    "hanging_modes": "Hanging chain, small oscillations: left, relative error of the discrete mode "
    "frequencies against the continuum (j_0,n/2) sqrt(g/L) against the number of links; right, the "
    "simulated frequency of the first mode against the discrete linear one, against the time step, "
    "for RATTLE and Moreau-Jean.",
    "falling": "Vertical chain falling onto the floor: left, the mean floor force over the weight "
    "landed against time (finest N), tending to 3; right, errors against N (cumulative floor impulse "
    "against mu g^2 t^3/2, and the force ratio against 3) and of the free fall of the top against dt.",
    "energy": "Conservative variant (RATTLE), a swinging chain pinned at one end: relative energy "
    "error over the run; it stays bounded with no drift.",
    "heap": "A chain lifted from a heap at constant speed: error of the impulse delivered against the "
    "continuum mu U^2 t + mu g U t^2/2 (against N) and against the exact discrete answer (against dt).",
    "cost": "Cost per step against the number of links, with every node resting on the floor and with "
    "no floor (a hanging chain): linear in N.",
}


def _loglog(ax, x, y, label, **kw):
    ax.loglog(x, y, "o-", ms=3, label=label, **kw)


def plot_all(d: Path, bench_csv: Path, outdir: Path) -> list[Path]:
    d, outdir = Path(d), Path(outdir)
    made = []
    hn, _, _ = read_csv(d / "hanging_by_n.csv")
    hd, _, _ = read_csv(d / "hanging_by_dt.csv")
    fig, axs = plt.subplots(1, 2, figsize=(8, 3.3))
    for mode in sorted(set(hn["mode"])):
        m = hn["mode"] == mode
        _loglog(axs[0], hn["n_links"][m], hn["rel_error"][m], f"mode {int(mode)}")
    axs[0].set(xlabel="links N", ylabel="|omega_N - omega| / omega")
    meth = np.array(hd["method"])
    for name in ("rattle", "moreau"):
        m = meth == name
        _loglog(axs[1], hd["dt"][m], hd["rel_error"][m], name)
    axs[1].set(xlabel=r"$\Delta t / \sqrt{L/g}$", ylabel="simulated vs discrete frequency")
    for ax in axs:
        ax.legend()
    made.append(save(fig, outdir / "hanging_modes.png"))

    ff, _, _ = read_csv(d / "falling_force.csv")
    fn, _, _ = read_csv(d / "falling_by_n.csv")
    fd, _, _ = read_csv(d / "falling_by_dt.csv")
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
    made.append(save(fig, outdir / "falling.png"))

    er, _, _ = read_csv(d / "energy_run.csv")
    fig, ax = plt.subplots(figsize=(5, 3.2))
    ax.plot(er["t"], er["rel_energy_error"], lw=0.8)
    ax.set(xlabel=r"$t / \sqrt{L/g}$", ylabel=r"$(E - E_0)/|E_0|$")
    made.append(save(fig, outdir / "energy.png"))

    hb, _, _ = read_csv(d / "heap_by_n.csv")
    hdt, _, _ = read_csv(d / "heap_by_dt.csv")
    fig, axs = plt.subplots(1, 2, figsize=(8, 3.2))
    _loglog(axs[0], hb["n_links"], hb["impulse_rel_error"], "vs continuum")
    axs[0].set(xlabel="links N", ylabel="relative error of the impulse")
    _loglog(axs[1], hdt["dt"], hdt["impulse_error_vs_discrete"], "vs exact discrete")
    axs[1].set(xlabel=r"$\Delta t / \sqrt{L/g}$")
    for ax in axs:
        ax.legend()
    made.append(save(fig, outdir / "heap.png"))

    b, _, _ = read_csv(bench_csv)
    fl = np.array([str(x) == "True" for x in b["floor"]])
    fig, ax = plt.subplots(figsize=(5, 3.4))
    for m, label in ((fl, "floor (all nodes in contact)"), (~fl, "no floor")):
        _loglog(ax, b["n_links"][m], b["s_per_step"][m] * 1e6, label)
    n = np.array([10, 1e4])
    ax.loglog(n, n * 0.1, "k:", lw=1, label="100 ns per link")
    ax.set(xlabel="links N", ylabel="wall time per step (us)")
    ax.legend()
    made.append(save(fig, outdir / "cost.png"))
    return made
