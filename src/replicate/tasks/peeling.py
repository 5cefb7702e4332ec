"""Workflow task of appendix C: peel-force curves, the Kendall-Rivlin gap, the wave-speed limit,
and the checks of the extremes against 50-digit mpmath."""

from __future__ import annotations

import math
import time
from pathlib import Path

import mpmath as mp
import numpy as np
import sympy as sp

from replicate.continuum import peeling
from replicate.infra.provenance import provenance, read_json, write_csv, write_json
from replicate.reporting import claims as cl


def _theta_grid(p):
    return np.concatenate(
        [
            np.geomspace(p["theta_min"], 0.1, p["n_theta"] // 2, endpoint=False),
            np.linspace(0.1, np.pi, p["n_theta"] - p["n_theta"] // 2),
        ]
    )


def curves(p: dict) -> dict[str, list]:
    th = _theta_grid(p)
    rows = {"theta": [], "model": [], "parameter": [], "value": [], "force": []}

    def add(model, name, value, force):
        n = th.size
        rows["theta"] += list(th)
        rows["model"] += [model] * n
        rows["parameter"] += [name] * n
        rows["value"] += [value] * n
        rows["force"] += list(force)

    add("rivlin", "", None, peeling.rivlin_force(th))
    for lam in p["stiffness_values"]:
        add("kendall", "stiffness", lam, peeling.kendall_force(th, lam))
    for m in p["kinetic_values"]:
        add("inertial", "kinetic", m, peeling.inertial_force(th, m))
    return rows


def gap(p: dict) -> dict[str, list]:
    lam = np.geomspace(p["stiffness_min"], p["stiffness_max"], p["n_stiffness"])
    rows = {"stiffness": [], "theta": [], "gap": [], "gap_asymptotic": []}
    for th in p["gap_angles"]:
        a = float(peeling.one_minus_cos(th))
        rows["stiffness"] += list(lam)
        rows["theta"] += [th] * lam.size
        rows["gap"] += list(peeling.kendall_gap(th, lam))
        rows["gap_asymptotic"] += list(1.0 / (2.0 * lam * a * a))
    return rows


def wave_speed(p: dict) -> dict[str, list]:
    beta = np.linspace(0.0, p["beta_max"], p["n_beta"])
    rows = {"theta": [], "beta": [], "adhesion_over_pull": [], "admissible": []}
    for th in p["pull_angles"]:
        for b in beta:
            try:
                val, ok = float(peeling.adhesion_at_given_pull(th, b)), True
            except peeling.InadmissiblePeel:
                val, ok = None, False
            rows["theta"].append(th)
            rows["beta"].append(float(b))
            rows["adhesion_over_pull"].append(val)
            rows["admissible"].append(ok)
    return rows


def checks(p: dict, audit_json: str | Path) -> dict:
    dps = p["reference_dps"]
    extremes = []
    for th, lam in [
        (1e-8, 1e12),
        (1e-8, math.inf),
        (math.pi, 1e12),
        (math.pi, math.inf),
        (1e-8, 1.0),
        (0.0, 1e12),
        (1.0, 1e12),
        (1e-4, 1e12),
    ]:
        num = float(peeling.kendall_force(th, lam))
        ref = peeling.kendall_force_mp(th, lam, dps)
        naive = textbook_root(th, lam)
        extremes.append(
            {
                "theta": th,
                "stiffness": None if math.isinf(lam) else lam,
                "force": num,
                "reference": mp.nstr(ref, 25),
                "rel_error": float(abs(num - ref) / ref),
                "textbook_rel_error": float(abs(naive - ref) / ref) if math.isfinite(naive) else None,
            }
        )
    gap_refs = []
    for th, lam in [(1e-8, 1e12), (1.0, 1e12), (math.pi, 1e3)]:
        with mp.workdps(dps):
            g_ref = peeling.kendall_force_mp(th, math.inf, dps) / peeling.kendall_force_mp(th, lam, dps) - 1
        g = float(peeling.kendall_gap(th, lam))
        gap_refs.append({"theta": th, "stiffness": lam, "gap": g, "rel_error": float(abs(g - g_ref) / g_ref)})
    d = peeling.derive()
    th, dd, mu, Gam = sp.symbols("theta d mu Gamma", positive=True)
    sd = sp.Symbol("sdot", real=True, nonzero=True)
    law = mu * sd**2 + Gam / (dd * (1 - sp.cos(th)))
    audit = {r["label"]: r["verdict"] for r in read_json(audit_json)["records"]}
    theta_small = 1e-8
    return {
        "extremes": extremes,
        "gap_against_mpmath": gap_refs,
        "max_rel_error": max(x["rel_error"] for x in extremes + gap_refs),
        "textbook_root_max_rel_error": max((x["textbook_rel_error"] for x in extremes
                                            if x["textbook_rel_error"] is not None), default=None),
        "textbook_root_not_finite": sum(x["textbook_rel_error"] is None for x in extremes),
        "small_angle_coefficient": float(theta_small**2 * peeling.rivlin_force(theta_small)),
        "force_at_pi": float(peeling.rivlin_force(math.pi)),
        "angle_as_adhesion_vanishes": [
            {
                "force_over_adhesion": phi,
                "theta": float(peeling.rivlin_angle(phi)),
                "sqrt_2_over_phi": math.sqrt(2 / phi),
            }
            for phi in (1e2, 1e6, 1e12)
        ],
        "derivation": {k: str(v) for k, v in d.items()},
        "derived_equals_law_with_inertia": sp.simplify(d["sigma_plus_inertial"] - law) == 0,
        "quasi_static_equals_rivlin_kendall": sp.simplify(d["sigma_plus_quasi_static"] - law.subs(mu, 0))
        == 0,
        "kendall_tends_to_rivlin": str(d["kendall_inextensible_limit"]) == "1/a",
        "audit_verdicts": {
            k: audit[k]
            for k in (
                "kendall_comparison_equation",
                "prose:peel_force_with_inertia",
                "prose:rivlin_special_cases",
                "peeling_energy_jump",
            )
        },
    }


CURVE_UNITS = {"theta": "rad", "model": "", "parameter": "", "value": "1", "force": "Gamma (F/(b Gamma))"}
GAP_UNITS = {"stiffness": "1 (E d/Gamma)", "theta": "rad", "gap": "1", "gap_asymptotic": "1"}
WAVE_UNITS = {
    "theta": "rad",
    "beta": "1 (V/sqrt(sigma+/mu))",
    "adhesion_over_pull": "1 (Gamma b/F)",
    "admissible": "",
}


def run(p: dict, audit_json, curves_csv, gap_csv, wave_csv, checks_json, claim_thresholds: dict) -> dict:
    """The peel force curves, Kendall's gap, the wave-speed limit and the checks, to the files
    given; the checks' claims block (``claim_thresholds``: config ``claims.peeling``)."""
    start = time.perf_counter()
    c, g, w = curves(p), gap(p), wave_speed(p)
    ch = checks(p, audit_json)
    ch["claims"] = claims(ch, claim_thresholds, cl.relative([audit_json], checks_json))
    prov = provenance(p, time.perf_counter() - start)
    write_csv(curves_csv, c, CURVE_UNITS, prov)
    write_csv(gap_csv, g, GAP_UNITS, prov)
    write_csv(wave_csv, w, WAVE_UNITS, prov)
    write_json(checks_json, ch, prov)
    return ch


def claims(ch: dict, th: dict, inputs: list[str]) -> dict:
    """The peeling-numerics claim of appendix C: the extremes within ``claims.peeling.rel_error_max``
    of mpmath, and the limits and the derived law as stated."""
    tol = th["rel_error_max"]
    keys = ("max_rel_error", "small_angle_coefficient", "kendall_tends_to_rivlin",
            "derived_equals_law_with_inertia", "quasi_static_equals_rivlin_kendall")
    ok = (ch["max_rel_error"] < tol and ch["kendall_tends_to_rivlin"] and ch["derived_equals_law_with_inertia"]
          and ch["quasi_static_equals_rivlin_kendall"])
    naive, lost = ch["textbook_root_max_rel_error"], ch["textbook_root_not_finite"]
    naive_ok = lost == 0 and naive is not None and naive < tol
    ctrl = cl.control("the textbook root lambda (sqrt(a^2 + 2/lambda) - a), a = 1 - cos theta, at the same extremes "
                      "against mpmath", {"max_rel_error": naive, "not_finite": lost},
                      cl.verdict(naive_ok and ch["kendall_tends_to_rivlin"] and ch["derived_equals_law_with_inertia"]
                                 and ch["quasi_static_equals_rivlin_kendall"]))
    return {"peeling-numerics": cl.entry({k: ch[k] for k in keys}, {"claims.peeling.rel_error_max": tol},
                                         cl.verdict(ok), ctrl, inputs)}


def textbook_root(theta: float, stiffness: float) -> float:
    """Kendall's root as textbooks write it, lambda (sqrt(a^2 + 2/lambda) - a) with a = 1 - cos theta
    in floating point (the inextensible law 1/a at lambda = inf): the control of the extremes, which
    loses the digits :func:`replicate.continuum.peeling.kendall_force` keeps (inf where a rounds to 0)."""
    a = 1.0 - math.cos(theta)
    with np.errstate(divide="ignore", invalid="ignore"):
        if math.isinf(stiffness):
            return float(np.float64(1.0) / a)
        return float(stiffness * (math.sqrt(a * a + 2.0 / stiffness) - a))
