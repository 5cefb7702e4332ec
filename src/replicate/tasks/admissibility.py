"""Workflow task of section VI: kinematics, admissibility diagrams and maps, and the kink
criterion on steady catenary arches and in a transient counter-example."""

from __future__ import annotations

import math
import time

import numpy as np
from scipy.optimize import brentq

from replicate.continuum import admissibility, steady_arch
from replicate.infra.provenance import provenance, write_csv, write_json
from replicate.reporting import claims as cl


def kinematics_check(n: int = 2000, seed: int = 1) -> dict:
    """Random flowing-string states: the velocity constraint and shock speed of the stated
    kinematics, evaluated with explicit vectors (`velocity_constraint`, `shock_speed`)."""
    rng = np.random.default_rng(seed)
    out = {}
    for kind in ("impact", "pickup"):
        th = rng.uniform(0.01, np.pi - 0.01, n)
        a, V = rng.uniform(0, 3, n), rng.uniform(0, 3, n)
        t_m, t_p = admissibility.tangents(kind, th)
        if kind == "impact":
            k = admissibility.impact_kinematics(a, V)
            v_m = k["T1"][:, None] * t_m - V[:, None] * t_p
            v_p = k["T2"][:, None] * t_p
        else:
            k = admissibility.pickup_kinematics(a, V)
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
            t_m, t_p = admissibility.tangents(kind, th)
            st = t_m + t_p
            proj = float(st @ admissibility.N)  # P = p N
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
        a, proj, allowed = admissibility.sign_map(kind, p["n_angles"])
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
        s = admissibility.supplies(kind, th[:, None], r[None, :])
        cls = admissibility.classify(s)
        for key in ("theta", "speed_ratio", "p", "jump_sigma", "E", "E_compatibility"):
            rows[key] += list(np.ravel(s[key]))
        rows["class"] += list(cls.ravel())
        rows["kind"] += [kind] * cls.size
        reaction = s["p"] > 1e-12
        summary[kind] = {
            "points": int(cls.size),
            "admissible_fraction_where_reaction": float(np.mean(cls[reaction] == admissibility.ADMISSIBLE)),
            "admissible_points": int(np.sum(cls == admissibility.ADMISSIBLE)),
            "E_two_ways_max_difference": float(np.nanmax(np.abs(s["E"] - s["E_compatibility"]))),
            "jump_sigma_min_where_admissible": (
                float(s["jump_sigma"][cls == admissibility.ADMISSIBLE].min())
                if np.any(cls == admissibility.ADMISSIBLE) else None
            ),
            "reaction_iff_supersonic": bool(np.all(reaction == (s["speed_ratio"] > 1 + 1e-12))),
            "tangential_reaction_max": float(np.abs(s["P_tangential"]).max()),
        }
    return rows, summary


def catenary(p: dict) -> tuple[dict[str, list], dict]:
    """Steady arches solved from the bulk equation (replicate.continuum.steady_arch) over heights and flow
    speeds; the kink criterion read at each touchdown, and compared with the closed form."""
    start = time.perf_counter()
    heights = np.geomspace(p["arch_height_min"], p["arch_height_max"], p["n_arch_height"])
    speeds = np.geomspace(p["arch_speed_min"], p["arch_speed_max"], p["n_arch_speed"])
    rows = {
        k: []
        for k in ("height", "flow_speed", "contact_angle", "arch_exists", "ratio", "margin", "ratio_closed_form")
    }
    arches, cat_err, closed_err, sagging = [], 0.0, 0.0, []
    for H in heights:
        arch = steady_arch.solve_arch(float(H), tol=p["arch_tol"])
        arches.append(arch)
        cat_err = max(cat_err, arch.catenary_error)
        a = steady_arch.catenary_parameter(float(H))
        for c in speeds:
            try:
                ratio = steady_arch.criterion_ratio(arch, float(c))
                margin = steady_arch.criterion_margin(arch, float(c))
            except steady_arch.ArchError:  # compressive: no string arch at this speed
                ratio = margin = None
            else:
                sagging.append(sagging_margin(arch.tau_minus, float(c)))
            closed = None
            if ratio is not None:
                closed = float(admissibility.catenary_arch_criterion(c * c / a, arch.contact_angle))
                closed_err = max(closed_err, abs(ratio - closed) / closed)
            values = (H, c, arch.contact_angle, ratio is not None, ratio, margin, closed)
            for k, v in zip(rows, values, strict=True):
                rows[k].append(v)
    exists = [r for r in rows["ratio"] if r is not None]
    margins = [m for m in rows["margin"] if m is not None]
    summary = {
        "heights": len(heights),
        "flow_speeds": len(speeds),
        "arches": len(exists),
        "pairs_without_a_string_arch": len(rows["ratio"]) - len(exists),
        "min_ratio": min(exists) if exists else None,
        "min_margin": min(margins) if margins else None,
        "criterion_holds_everywhere": bool(margins) and all(m > 0.0 for m in margins),
        # the control: the same arches and flow speeds with gravity's side of the curve flipped
        "sagging_criterion_holds_everywhere": bool(sagging) and all(m > 0.0 for m in sagging),
        "sagging_max_margin": max(sagging) if sagging else None,
        "tau_minus_max": max(x.tau_minus for x in arches),
        "contact_angle_range_deg": [float(np.degrees(min(x.contact_angle for x in arches))),
                                    float(np.degrees(max(x.contact_angle for x in arches)))],
        "catenary_error_max": cat_err,
        "closed_form_ratio_rel_error_max": closed_err,
        "closed_form_ratio_error_over_tol": closed_err / p["arch_tol"],
        "collocation_nodes_max": max(x.nfev for x in arches),
        "wall_time_s": time.perf_counter() - start,
    }
    return rows, summary


def sagging_margin(tau_minus: float, flow_speed: float) -> float:
    """The control of the arches' criterion: mu s0'^2/sigma- - 1 for the same touchdown with the
    curvature term's sign flipped, a line sagging (concave up) under the same flow.  The arch's
    effective tension tau- = sigma- - mu T^2 < 0 (``prose:steady_catenary_tension``) becomes
    -tau- > 0, so sigma- = mu T^2 - tau- exceeds mu T^2 and the margin is negative: the test of
    the claim must fail on it."""
    q = (tau_minus / flow_speed) / flow_speed  # tau-/c^2 < 0, without overflow of c^2
    return q / (1.0 - q)


def _touchdown_speed(a: float, h: float, rate: float, step: float = 1e-4) -> float:
    """|s0'| of the touchdown point of a catenary line of parameter a whose top is lowered at
    ``rate``, from the catenary itself rather than from the closed form of
    `lowering_critical_speed`: the suspended length L_s(h) = a sinh(x_h/a), a cosh(x_h/a) = a + h,
    differentiated in h by a five-point stencil."""

    def suspended(hh):
        return a * math.sinh(math.acosh(1.0 + hh / a))

    d = step * h
    dL = (-suspended(h + 2 * d) + 8 * suspended(h + d) - 8 * suspended(h - d) + suspended(h - 2 * d)) / (12 * d)
    return rate * dL


def lowering(p: dict) -> tuple[dict[str, list], dict]:
    """Quasi-static lowering at the configured speeds: a kink at touchdown iff |s0'| > sqrt(H/mu),
    with H = mu g a the tension at the touchdown; |s0'| from the geometry of the line."""
    r = np.geomspace(p["a_over_h_min"], p["a_over_h_max"], p["n_a_over_h"])
    crit = admissibility.lowering_critical_speed(r)
    # the critical speed again, as the root of the criterion with |s0'| from the geometry
    numeric = [brentq(lambda v, x=x: _touchdown_speed(x, 1.0, v) ** 2 - x, 1e-9, 10.0, xtol=1e-15) for x in r]
    rows = {"a_over_h": list(r), "critical_speed": list(crit), "critical_speed_from_geometry": numeric}
    examples = []
    for x in p["lowering_a_over_h"]:
        for v in p["lowering_speeds"]:
            s0 = _touchdown_speed(x, 1.0, v)
            examples.append({"a_over_h": x, "speed": v, "touchdown_speed": s0, "wave_speed": math.sqrt(x),
                             "kink": bool(s0 > math.sqrt(x))})
    summary = {
        "critical_speed_at_a_over_h_1": float(admissibility.lowering_critical_speed(1.0)),
        "closed_form_vs_geometry_rel_error_max": float(np.max(np.abs(np.asarray(numeric) - crit) / crit)),
        "examples": examples,
        "smooth_touchdowns": sum(not e["kink"] for e in examples),
        "kinked_touchdowns": sum(e["kink"] for e in examples),
        "criterion_can_fail": any(not e["kink"] for e in examples),
        "max_critical_speed": float(crit.max()),
    }
    return rows, summary


def run(p: dict, diagrams_csv, sign_map_csv, kink_map_csv, catenary_csv, lowering_csv, checks_json) -> dict:
    """Section VI's diagrams, maps, arches and lowering, and the checks, to the files given."""
    start = time.perf_counter()
    km_rows, km = kink_map(p)
    cat_rows, cat = catenary(p)
    low_rows, low = lowering(p)
    data = {"kinematics": kinematics_check(), "kink_map": km, "catenary": cat, "lowering": low}
    prov = provenance(p, time.perf_counter() - start)
    dg = diagrams(p)
    write_csv(
        diagrams_csv,
        dg,
        {k: "1" for k in dg} | {"kind": "", "theta": "rad", "admissible": ""},
        prov,
    )
    sm = sign_maps(p)
    write_csv(
        sign_map_csv,
        sm,
        {"kind": "", "alpha_minus": "rad", "alpha_plus": "rad", "P_dot_sum_over_p": "1", "allowed": ""},
        prov,
    )
    write_csv(
        kink_map_csv,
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
        catenary_csv,
        cat_rows,
        {
            "height": "span",
            "flow_speed": "sqrt(g span)",
            "contact_angle": "rad",
            "arch_exists": "",
            "ratio": "1 (|s0'|/sqrt(sigma-/mu))",
            "margin": "1 (mu s0'^2/sigma- - 1)",
            "ratio_closed_form": "1",
        },
        prov,
    )
    write_csv(
        lowering_csv,
        low_rows,
        {"a_over_h": "1", "critical_speed": "sqrt(g h)", "critical_speed_from_geometry": "sqrt(g h)"},
        prov,
    )
    data["claims"] = claims(data)
    write_json(checks_json, data, prov)
    return data


def claims(data: dict) -> dict:
    """The claims of section VI that the maps, arches and lowering measure (exact tests: no threshold)."""
    km, c, low = data["kink_map"], data["catenary"], data["lowering"]
    i, p = km["impact"], km["pickup"]
    maps = {"impact_admissible_fraction_where_reaction": i["admissible_fraction_where_reaction"],
            "pickup_admissible_points": p["admissible_points"], "pickup_points": p["points"],
            "E_two_ways_max_difference": max(i["E_two_ways_max_difference"], p["E_two_ways_max_difference"])}
    ok = i["admissible_fraction_where_reaction"] == 1.0 and p["admissible_points"] == 0
    arches = {k: c[k] for k in ("arches", "heights", "flow_speeds", "closed_form_ratio_rel_error_max",
                                "criterion_holds_everywhere", "min_ratio")}
    arches.update(lowering_smooth=low["smooth_touchdowns"], lowering_examples=len(low["examples"]),
                  lowering_critical_speed_at_a_over_h_1=low["critical_speed_at_a_over_h_1"],
                  criterion_can_fail=low["criterion_can_fail"])
    # control of the maps: the impact's test read on the pick-up's map and the pick-up's on the
    # impact's (the kinematics of the contact reversed); the sign identity must then fail
    swapped = {"pickup_admissible_fraction_where_reaction": p["admissible_fraction_where_reaction"],
               "impact_admissible_points": i["admissible_points"], "impact_points": i["points"]}
    ctrl_ok = p["admissible_fraction_where_reaction"] == 1.0 and i["admissible_points"] == 0
    ctrl_maps = cl.control("the contact's kinematics reversed: the impact's test read on the pick-up map, and the "
                           "pick-up's on the impact map", swapped, cl.verdict(ctrl_ok))
    ctrl_arches = cl.control(
        "the curvature term's sign flipped: the same touchdowns of a line sagging (concave up) under the same flow",
        {"criterion_holds_everywhere": c["sagging_criterion_holds_everywhere"],
         "max_margin": c["sagging_max_margin"]},
        cl.verdict(c["sagging_criterion_holds_everywhere"] and low["criterion_can_fail"]))
    return {"admissibility-maps": cl.entry(maps, {}, cl.verdict(ok), ctrl_maps),
            "kink-criterion-arches": cl.entry(
                arches, {}, cl.verdict(c["criterion_holds_everywhere"] and low["criterion_can_fail"]), ctrl_arches)}
