"""Workflow task of section VI: kinematics, admissibility diagrams and maps, and the kink
criterion on steady catenary arches and in a transient counter-example."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from .. import admissibility as ad
from ..provenance import provenance, write_csv, write_json


def kinematics_check(n: int = 2000, seed: int = 1) -> dict:
    """Random flowing-string states: the velocity constraint and shock speed of the stated
    kinematics, evaluated with explicit vectors (`velocity_constraint`, `shock_speed`)."""
    rng = np.random.default_rng(seed)
    out = {}
    for kind in ("impact", "pickup"):
        th = rng.uniform(0.01, np.pi - 0.01, n)
        a, V = rng.uniform(0, 3, n), rng.uniform(0, 3, n)
        t_m, t_p = ad.tangents(kind, th)
        if kind == "impact":
            k = ad.impact_kinematics(a, V)
            v_m = k["T1"][:, None] * t_m - V[:, None] * t_p
            v_p = k["T2"][:, None] * t_p
        else:
            k = ad.pickup_kinematics(a, V)
            v_m = k["T1"][:, None] * t_m
            v_p = k["T2"][:, None] * t_p - V[:, None] * t_m
        jv, st, jt = v_p - v_m, t_p + t_m, t_p - t_m
        constraint = np.abs(np.sum(jv * st, axis=1))
        speed = np.abs(np.sum(jv * jt, axis=1) + k["sdot"] * np.sum(jt * jt, axis=1))
        # velocity_compatibility itself: v+ + s0' t+ = v- + s0' t-
        compat = np.abs(v_p + k["sdot"][:, None] * t_p - v_m - k["sdot"][:, None] * t_m).max(axis=1)
        out[kind] = {
            "samples": n,
            "velocity_constraint_max": float(constraint.max()),
            "shock_speed_max": float(speed.max()),
            "velocity_compatibility_max": float(compat.max()),
        }
    return out


def diagrams(p: dict) -> dict[str, list]:
    """The paper's panel-b diagrams: tangents, their sum and the sign of P.{t} at sample angles."""
    rows = {
        k: []
        for k in (
            "kind",
            "theta",
            "tm_x",
            "tm_y",
            "tp_x",
            "tp_y",
            "sum_x",
            "sum_y",
            "P_dot_sum_over_p",
            "admissible",
        )
    }
    for kind in ("impact", "pickup"):
        for th in p["diagram_angles"]:
            t_m, t_p = ad.tangents(kind, th)
            st = t_m + t_p
            proj = float(st @ ad.N)  # P = p N
            for key, val in zip(
                ("tm_x", "tm_y", "tp_x", "tp_y", "sum_x", "sum_y"), (*t_m, *t_p, *st), strict=True
            ):
                rows[key].append(float(val))
            rows["kind"].append(kind)
            rows["theta"].append(float(th))
            rows["P_dot_sum_over_p"].append(proj)
            rows["admissible"].append(bool(proj <= 1e-15))
    return rows


def sign_maps(p: dict) -> dict[str, list]:
    rows = {k: [] for k in ("kind", "alpha_minus", "alpha_plus", "P_dot_sum_over_p", "allowed")}
    for kind in ("impact", "pickup"):
        a, proj, allowed = ad.sign_map(kind, p["n_angles"])
        am, ap = np.meshgrid(a, a, indexing="ij")
        rows["kind"] += [kind] * am.size
        rows["alpha_minus"] += list(am.ravel())
        rows["alpha_plus"] += list(ap.ravel())
        rows["P_dot_sum_over_p"] += list(proj.ravel())
        rows["allowed"] += list(allowed.ravel())
    return rows


def kink_map(p: dict) -> tuple[dict[str, list], dict]:
    th = np.linspace(0.0, np.pi, p["n_theta"])[1:-1]
    r = np.linspace(0.0, p["speed_ratio_max"], p["n_speed"])
    rows = {
        k: [] for k in ("kind", "theta", "speed_ratio", "p", "jump_sigma", "E", "E_compatibility", "class")
    }
    summary = {}
    for kind in ("impact", "pickup"):
        s = ad.supplies(kind, th[:, None], r[None, :])
        cls = ad.classify(s)
        for key in ("theta", "speed_ratio", "p", "jump_sigma", "E", "E_compatibility"):
            rows[key] += list(np.ravel(s[key]))
        rows["class"] += list(cls.ravel())
        rows["kind"] += [kind] * cls.size
        reaction = s["p"] > 1e-12
        summary[kind] = {
            "points": int(cls.size),
            "admissible_fraction_where_reaction": float(np.mean(cls[reaction] == ad.ADMISSIBLE)),
            "admissible_points": int(np.sum(cls == ad.ADMISSIBLE)),
            "E_two_ways_max_difference": float(np.nanmax(np.abs(s["E"] - s["E_compatibility"]))),
            "jump_sigma_min_where_admissible": (
                float(s["jump_sigma"][cls == ad.ADMISSIBLE].min()) if np.any(cls == ad.ADMISSIBLE) else None
            ),
            "reaction_iff_supersonic": bool(np.all(reaction == (s["speed_ratio"] > 1 + 1e-12))),
            "tangential_reaction_max": float(np.abs(s["P_tangential"]).max()),
        }
    return rows, summary


def catenary(p: dict) -> tuple[dict[str, list], dict]:
    fr = np.geomspace(p["froude_min"], p["froude_max"], p["n_froude"])
    th = np.linspace(0.0, np.deg2rad(p["arch_angle_max_deg"]), p["n_arch_angle"])
    FR, TH = np.meshgrid(fr, th, indexing="ij")
    ratio = ad.catenary_arch_criterion(FR, TH)
    exists = np.isfinite(ratio)
    rows = {
        "froude": list(FR.ravel()),
        "theta": list(TH.ravel()),
        "ratio": [float(x) if np.isfinite(x) else None for x in ratio.ravel()],
        "arch_exists": list(exists.ravel()),
    }
    summary = {
        "arches": int(exists.sum()),
        "min_ratio": float(np.min(ratio[exists])),
        "criterion_holds_everywhere": bool(np.all(ratio[exists] > 1.0)),
    }
    return rows, summary


def lowering(p: dict) -> tuple[dict[str, list], dict]:
    r = np.geomspace(p["a_over_h_min"], p["a_over_h_max"], p["n_a_over_h"])
    crit = ad.lowering_critical_speed(r)
    rows = {"a_over_h": list(r), "critical_speed": list(crit)}
    # one slow and one fast lowering at a/h = 1: the criterion fails, then holds
    c1 = float(ad.lowering_critical_speed(1.0))
    summary = {
        "critical_speed_at_a_over_h_1": c1,
        "examples": [{"a_over_h": 1.0, "speed": s, "kink": bool(s > c1)} for s in (0.1 * c1, 2 * c1)],
        "max_critical_speed": float(crit.max()),
    }
    return rows, summary


def run(p: dict, out_dir) -> dict:
    start = time.perf_counter()
    out_dir = Path(out_dir)
    km_rows, km = kink_map(p)
    cat_rows, cat = catenary(p)
    low_rows, low = lowering(p)
    data = {"kinematics": kinematics_check(), "kink_map": km, "catenary": cat, "lowering": low}
    prov = provenance(p, time.perf_counter() - start)
    dg = diagrams(p)
    write_csv(
        out_dir / "diagrams.csv",
        dg,
        {k: "1" for k in dg} | {"kind": "", "theta": "rad", "admissible": ""},
        prov,
    )
    sm = sign_maps(p)
    write_csv(
        out_dir / "sign_map.csv",
        sm,
        {"kind": "", "alpha_minus": "rad", "alpha_plus": "rad", "P_dot_sum_over_p": "1", "allowed": ""},
        prov,
    )
    write_csv(
        out_dir / "kink_map.csv",
        km_rows,
        {
            "kind": "",
            "theta": "rad",
            "speed_ratio": "1 (|s0'|/sqrt(sigma_f/mu))",
            "p": "sigma_f",
            "jump_sigma": "sigma_f",
            "E": "sigma_f^(3/2) mu^(-1/2)",
            "E_compatibility": "sigma_f^(3/2) mu^(-1/2)",
            "class": "0 no reaction, 1 admissible, 2 injects energy, 3 P = 0",
        },
        prov,
    )
    write_csv(
        out_dir / "catenary_criterion.csv",
        cat_rows,
        {"froude": "1 (T^2/(g a))", "theta": "rad", "ratio": "1 (|s0'|/sqrt(sigma-/mu))", "arch_exists": ""},
        prov,
    )
    write_csv(out_dir / "lowering.csv", low_rows, {"a_over_h": "1", "critical_speed": "sqrt(g h)"}, prov)
    write_json(out_dir / "checks.json", data, prov)
    return data
