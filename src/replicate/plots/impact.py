"""The bubble's impact point: the kinked fraction of the records and their angle by N, and the
floor's reaction over projection_momentum's prediction along dt at the finest N; the taut impact's
records, slack, kinked and both, by the tension ratio (read from the summary of
replicate.tasks.impact)."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt

from replicate.infra.provenance import read_json
from replicate.plots.common import save


def plot_impact(summary_json: str | Path, path: str | Path) -> Path:
    s = read_json(summary_json)
    fig, (a, b, c, d) = plt.subplots(1, 4, figsize=(13, 3.2))
    for phase, style in (("blade", "o-"), ("free", "s-")):
        q = s["records"][phase]
        ns = [int(n) for n in q["kinked_fraction"]]
        a.plot(ns, list(q["kinked_fraction"].values()), style, label=f"{phase} phase")
        b.plot(ns, [v if v is not None else float("nan") for v in q["kinked_mean_deg"].values()], style,
               label=f"{phase}: kinked records")
        b.plot(ns, [v if v is not None else float("nan") for v in q["rest_mean_deg"].values()], style,
               mfc="none", alpha=0.6, label=f"{phase}: the rest")
    th = s["claims"]["bubble-impact"]["thresholds"]
    a.axhline(th["impact.thresholds.smooth_fraction"], color="0.5", ls=":", lw=1)
    a.axhline(th["impact.thresholds.kinked_fraction"], color="0.5", ls="--", lw=1)
    for ax in (a, b):
        ax.set_xscale("log", base=2)
        ax.set_xlabel("N")
        ax.legend()
    a.set_ylabel("fraction of records kinked")
    a.set_ylim(-0.03, 1.03)
    b.set_ylabel("mean impact jump (deg)")
    f = s["force"]
    dts = [float(d) for d in f["by_dt"]]
    c.plot(dts, list(f["by_dt"].values()), "o-", label=f"N = {f['N']}, along dt")
    c.axhline(1.0, color="k", lw=0.8)
    tol = s["claims"]["impact-force"]["thresholds"]["bubble.thresholds.force_rel_tolerance"]
    c.axhspan(1 - tol, 1 + tol, color="0.9")
    c.set_xscale("log", base=2)
    c.invert_xaxis()
    c.set_xlabel("dt (c/g)")
    c.set_ylabel(r"$P\cdot N$ / $-(\sigma^- - \mu \dot s_0^2)\sin\theta$")
    c.legend()
    t = s["taut"]["by_tension_ratio"]
    rs = [float(r) for r in t]
    for key, style, label in (("slack_fraction", "o-", "slack"), ("kinked_fraction", "s--", "kinked"),
                              ("taut_kinked_fraction", "^-", "taut and kinked")):
        d.plot(rs, [t[r][key] for r in t], style, label=label)
    d.set_xlabel(r"$\sigma^-/(\mu c^2)$ set by the floor load")
    d.set_ylabel("fraction of the taut impact's records")
    d.set_ylim(-0.03, 1.03)
    d.legend()
    return save(fig, path)
