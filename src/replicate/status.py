"""The replication status: headline results against their expected values, and each claim of
the paper with its verdict (reproduced, partly, not reproduced) and the measured value."""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path

import yaml

from .provenance import provenance, read_csv, read_json, write_json

REPRODUCED, PARTLY, NOT = "reproduced", "partly", "not reproduced"


Files = Mapping[str, "str | Path"]  # results files by their name relative to the results folder
#: the results files the claims read (the headlines read those their sources name)
CLAIM_FILES = (
    "symbolic/audit.json",
    "folded_chain/summary.csv",
    "admissibility/checks.json",
    "peeling/checks.json",
    "chain_validation/summary.json",
    "bubble/summary.json",
    "lowering/summary.json",
    "vibration/summary.json",
)


class StatusError(ValueError):
    """A malformed expectations file, or a headline whose value cannot be read."""


VERDICTS = (NOT, PARTLY, REPRODUCED)  # in rising order: a claim may not fall below its expected verdict
TOLERANCE_KEYS = {"rel", "abs", "max", "min"}


# ------------------------------------------------------------------------------------------
# expectations
# ------------------------------------------------------------------------------------------
def load_expected(path: str | Path) -> dict:
    """The expected headline values and claim verdicts, validated.

    ``headlines``: a list of ``{id, source, expected, tolerance?}``; a tolerance is ``{rel: x}``,
    ``{abs: x}``, or a range ``{min: a, max: b}`` (a bound without its other side is refused, so
    that a negative error or a sign flip cannot pass); no tolerance means exact equality.
    ``claims``: ``{claim id: lowest acceptable verdict}``.
    """
    try:
        data = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    except yaml.YAMLError as exc:
        raise StatusError(f"{path}: not valid YAML: {exc}") from exc
    if not isinstance(data, dict) or set(data) != {"headlines", "claims"}:
        raise StatusError(f"{path}: expected the two keys 'headlines' and 'claims'")
    seen = set()
    for h in data["headlines"]:
        hid = h.get("id")
        if hid in seen or not isinstance(hid, str):
            raise StatusError(f"{path}: headline id {hid!r} is missing or repeated")
        seen.add(hid)
        if not {"source", "expected"} <= set(h):
            raise StatusError(f"{path}: headline {hid} needs 'source' and 'expected'")
        src = h["source"]
        if not (("json" in src and "path" in src) or ("csv" in src and "column" in src)):
            raise StatusError(f"{path}: headline {hid}: a source names json + path or csv + column")
        if "csv" in src and ("where" in src) == (src.get("reduce") == "max"):
            raise StatusError(f"{path}: headline {hid}: a csv source takes either 'where' or 'reduce: max'")
        tol = h.get("tolerance")
        if tol is not None:
            keys = set(tol)
            if not keys or not keys <= TOLERANCE_KEYS or (keys & {"min", "max"} and keys != {"min", "max"}):
                raise StatusError(f"{path}: headline {hid}: tolerance {tol} is not rel, abs or min + max")
            if keys == {"min", "max"} and not tol["min"] <= tol["max"]:
                raise StatusError(f"{path}: headline {hid}: min {tol['min']} above max {tol['max']}")
    for cid, verdict in data["claims"].items():
        if verdict not in VERDICTS:
            raise StatusError(f"{path}: claim {cid}: verdict {verdict!r} is not one of {VERDICTS}")
    return data


# ------------------------------------------------------------------------------------------
# headline values
# ------------------------------------------------------------------------------------------
def _file(files: Mapping[str, str | Path], name: str) -> Path:
    """The results file a headline or claim names (``scene/file``), as the workflow declared it."""
    if name not in files:
        raise StatusError(f"{name} is not among the files given to the status ({sorted(files)})")
    return Path(files[name])


def extract(files: Mapping[str, str | Path], source: dict):
    """The value a headline ``source`` names, from the file ``files[source['json' or 'csv']]``."""
    if "json" in source:
        node = read_json(_file(files, source["json"]))
        for key in source["path"]:
            node = node[key]
        return node
    cols, _, _ = read_csv(_file(files, source["csv"]))
    values = list(cols[source["column"]])
    if "where" in source:
        rows = [
            i
            for i in range(len(values))
            if all(float(cols[k][i]) == float(v) for k, v in source["where"].items())
        ]
        if len(rows) != 1:
            raise StatusError(f"{source}: {len(rows)} rows match")
        return _num(values[rows[0]])
    nums = [_num(v) for v in values]
    if not nums or any(not isinstance(v, float) or not math.isfinite(v) for v in nums):
        raise StatusError(f"{source}: the column is empty or holds a value that is not a finite number")
    return max(nums)


def _num(v):
    return float(v) if not isinstance(v, str) else v


def compare(value, expected, tolerance: dict | None) -> bool:
    """True if ``value`` meets ``expected`` within ``tolerance`` (see :func:`load_expected`)."""
    if isinstance(value, float) and not math.isfinite(value):
        return False
    if tolerance is None:
        return value == expected
    if isinstance(value, (bool, str, list, dict)) or value is None:
        return False
    v, e = float(value), float(expected)
    if not math.isfinite(v):
        return False
    if "rel" in tolerance:
        return abs(v - e) <= tolerance["rel"] * abs(e)
    if "abs" in tolerance:
        return abs(v - e) <= tolerance["abs"]
    return tolerance["min"] <= v <= tolerance["max"]


def headlines(files: Mapping[str, str | Path], expected: dict) -> list[dict]:
    """Each expected headline with the value read now from ``files`` and its verdict."""
    out = []
    for item in expected["headlines"]:
        try:
            value = extract(files, item["source"])
            ok = compare(value, item["expected"], item.get("tolerance"))
            err = ""
        except (OSError, KeyError, ValueError, TypeError, IndexError) as exc:
            value, ok, err = None, False, f"{type(exc).__name__}: {exc}"
        out.append(
            {
                "id": item["id"],
                "value": value,
                "expected": item["expected"],
                "tolerance": item.get("tolerance"),
                "ok": ok,
                "error": err,
                "description": item.get("description", ""),
            }
        )
    return out


# ------------------------------------------------------------------------------------------
# claims of the paper
# ------------------------------------------------------------------------------------------
@dataclass
class Claim:
    id: str
    section: str
    claim: str
    paper: str
    measure: Callable[[Path], tuple[str, str]]


def _audit(results: Files) -> dict[str, dict]:
    return {r["label"]: r for r in read_json(_file(results, "symbolic/audit.json"))["records"]}


def _audit_claim(labels: list[str]) -> Callable[[Path], tuple[str, str]]:
    def measure(results: Files):
        recs = _audit(results)
        verdicts = {lab: recs[lab]["verdict"] for lab in labels}
        fails = [lab for lab, v in verdicts.items() if v == "fails"]
        text = "; ".join(f"`{lab}`: {v}" for lab, v in verdicts.items())
        return text, (PARTLY if fails else REPRODUCED)

    return measure


def _audit_sections(sections: list[str]) -> Callable[[Path], tuple[str, str]]:
    def measure(results: Files):
        recs = [r for r in _audit(results).values() if r["section"] in sections]
        n = {v: sum(r["verdict"] == v for r in recs) for v in ("holds", "holds-if", "fails", "definition")}
        text = ", ".join(f"{k} {v}" for k, v in n.items()) + f" of {len(recs)} equations"
        return text, (PARTLY if n["fails"] else REPRODUCED)

    return measure


def _summary(results: Files) -> dict:
    cols, _, prov = read_csv(_file(results, "folded_chain/summary.csv"))
    cols["reference_dps"] = prov["config"]["reference_dps"]
    return cols


def _row(cols, f):
    idx = [i for i, x in enumerate(cols["f"]) if float(x) == f]
    return idx[0] if idx else None


def _calkin_march(results: Files):
    cols = _summary(results)
    i = _row(cols, 0.0)
    if i is None:
        return "f = 0 not in the config", NOT
    e, T = cols["calkin_march_error"][i], cols["fall_time"][i]
    r = cols["fall_time_freefall_ratio"][i]
    return (
        f"max rel. error of v^2: {e:.1e}; fall time {T:.12f} sqrt(l/g) = {r:.10f} of free fall",
        REPRODUCED if e < 1e-10 else NOT,
    )


def _free_fall(results: Files):
    cols = _summary(results)
    i = _row(cols, 1.0)
    if i is None:
        return "f = 1 not in the config", NOT
    e, T = cols["free_fall_error"][i], cols["fall_time"][i]
    return (
        f"max error of x and sigma(0): {e:.1e}; fall time {T:.12f} sqrt(l/g)",
        REPRODUCED if e < 1e-10 else NOT,
    )


def _fall_times(results: Files):
    cols = _summary(results)
    e = max(cols["fall_time_rel_error"])
    q = max(cols["fall_time_quadrature_rel_error"])
    o = max(cols["ode_fall_time_rel_error"])
    text = (
        f"{len(cols['f'])} values of f; worst rel. error {e:.1e} against the closed form at "
        f"{cols['reference_dps']} digits, "
        f"closed form against quadrature {q:.1e}, independent ODE route {o:.1e}"
    )
    return text, REPRODUCED if max(e, o) < 1e-10 else NOT


def _energy(results: Files):
    cols = _summary(results)
    r, b = max(cols["energy_residual_max"]), max(cols["energy_budget_residual_max"])
    return f"pointwise residual {r:.1e}, integrated budget residual {b:.1e}", (
        REPRODUCED if max(r, b) < 1e-12 else NOT
    )


def _virga(results: Files):
    return _audit_claim(["falling_chain_sigma", "shock_governing_equation", "falling_chain_dynamic_weight"])(
        results
    )


def _adm(results: Files) -> dict:
    return read_json(_file(results, "admissibility/checks.json"))


def _maps(results: Files):
    km = _adm(results)["kink_map"]
    i, p = km["impact"], km["pickup"]
    text = (
        f"impact: admissible at {i['admissible_fraction_where_reaction']:.0%} of the points with a reaction; "
        f"pick-up: {p['admissible_points']} admissible points of {p['points']}; E two ways agree to "
        f"{max(i['E_two_ways_max_difference'], p['E_two_ways_max_difference']):.0e}"
    )
    ok = i["admissible_fraction_where_reaction"] == 1.0 and p["admissible_points"] == 0
    return text, REPRODUCED if ok else NOT


def _arches(results: Files):
    checks = _adm(results)
    c, low = checks["catenary"], checks["lowering"]
    text = (
        f"{c['arches']} steady arches solved from the bulk equation ({c['heights']} heights x "
        f"{c['flow_speeds']} flow speeds; closed form matched to {c['closed_form_ratio_rel_error_max']:.0e}): "
        f"criterion holds on all: {c['criterion_holds_everywhere']} (min ratio {c['min_ratio']:.4f}); "
        f"quasi-static lowering: {low['smooth_touchdowns']} of {len(low['examples'])} configured lowerings "
        f"touch down smoothly, below {low['critical_speed_at_a_over_h_1']:.3f} sqrt(g h) at a/h = 1"
    )
    ok = c["criterion_holds_everywhere"] and low["criterion_can_fail"]
    return text, REPRODUCED if ok else NOT


def _peel_numbers(results: Files):
    ch = read_json(_file(results, "peeling/checks.json"))
    text = (
        f"extremes against mpmath to {ch['max_rel_error']:.0e}; theta^2 F/(b Gamma) -> "
        f"{ch['small_angle_coefficient']:.12g}; Kendall -> Rivlin: {ch['kendall_tends_to_rivlin']}; "
        f"inertial law derived: {ch['derived_equals_law_with_inertia']}"
    )
    ok = (
        ch["max_rel_error"] < 1e-12
        and ch["kendall_tends_to_rivlin"]
        and ch["derived_equals_law_with_inertia"]
        and ch["quasi_static_equals_rivlin_kendall"]
    )
    return text, REPRODUCED if ok else NOT


def _bubble(results: Files) -> dict:
    return read_json(_file(results, "bubble/summary.json"))


def _by_n(by_n: dict, fmt: str, unit: str = "") -> str:
    """Values keyed by N, in rising N: "v1, v2 ... [unit] for N = n1, n2 ..." (n/a where missing)."""
    ns = sorted(by_n, key=int)
    values = ", ".join("n/a" if by_n[n] is None else format(by_n[n], fmt) for n in ns)
    return f"{values}{' ' + unit if unit else ''} for N = {', '.join(ns)}"


def _bend(by_n: dict, narrowing) -> str:
    """Bend lengths by N and the orders at which they narrow (1 at a kink, 0 at a smooth contact)."""
    orders = "not measured" if narrowing is None else ", ".join(f"{p:.2f}" for p in narrowing)
    return f"bend length {_by_n(by_n, '.2g')}, narrowing at order {orders}"


def _jumps(b: dict, phase: str, side: str) -> str:
    return _by_n(b["phases"][phase][f"{side}_jump_deg"]["by_n"], ".1f", "deg")


def _bubble_blade_pickup(results: Files):
    b = _bubble(results)
    call = b["phases"]["blade"]["pickup_contact"]["call"]
    off, floor = b["blade_pickup_error_finest_deg"], b["phases"]["blade"]["pickup_force"]["finest"]
    text = (f"blade phase, pick-up tangent jump {_jumps(b, 'blade', 'pickup')}: {call}; it tends to the blade "
            f"flank's angle acos(1 - b/r) = {b['flank_angle_deg']:.2f} deg (finest {off:.1f} deg off); the "
            f"floor's reaction at it is {floor:.1e} mu c^2: the blade supplies the kink's P")
    return text, REPRODUCED if call == "kinked" else PARTLY if call == "unclear" else NOT


def _bubble_free_pickup(results: Files):
    b = _bubble(results)
    call = b["phases"]["free"]["pickup_contact"]["call"]
    ratio = b["free_pickup_wave_speed_ratio"]
    kept, bend = b["free_pickup_jump_over_blade_by_n"], b["phases"]["free"]["pickup_bend"]
    kept_text = ", ".join(f"{kept[n]:.2f}" for n in sorted(kept, key=int))
    text = (f"after the blade withdraws, pick-up tangent jump {_jumps(b, 'free', 'pickup')}: {call}; "
            f"over the blade phase's jump {kept_text}. The pick-up point moves through the chain at "
            f"{ratio:.3f} of the transverse wave speed sqrt(sigma-/mu) with no floor reaction; its "
            f"{_bend(bend['by_n'], bend['narrowing'])} (a kink narrows at 1, a smooth contact at 0)")
    if b["free_pickup_carries_blade_kink"]:
        text += (": the discrete chain keeps the blade's kink as a free wave riding on the contact point, "
                 "the case sigma- = mu s0'^2 that projection_momentum leaves open")
    return text, REPRODUCED if call == "smooth" else PARTLY if call == "unclear" else NOT


def _bubble_impact(results: Files):
    b = _bubble(results)
    blade, free = (b["phases"][p]["impact_contact"]["call"] for p in ("blade", "free"))
    bends = {p: b["phases"][p]["impact_bend"] for p in ("blade", "free")}
    text = (f"impact tangent jump with the blade {_jumps(b, 'blade', 'impact')}, "
            f"{_bend(bends['blade']['by_n'], bends['blade']['narrowing'])} ({blade}); after it withdraws "
            f"{_jumps(b, 'free', 'impact')}, {_bend(bends['free']['by_n'], bends['free']['narrowing'])} ({free})")
    ok = blade == "smooth" and free == "kinked"
    return text, REPRODUCED if ok else PARTLY if free == "kinked" else NOT


def _impact_force(results: Files):
    b, v = _bubble(results), read_json(_file(results, "vibration/summary.json"))
    tol = b["provenance"]["config"]["thresholds"]["force_rel_tolerance"]
    rb = b["phases"]["free"]["impact_force_over_predicted"]["finest"]
    down = v["parts"]["down"]
    rv = down["force"] / down["force_predicted"] if down["force_predicted"] > 0 else None
    good = [r is not None and abs(r - 1) <= tol for r in (rb, rv)]
    text = (f"floor reaction at a kinked impact over -(sigma- - mu s0'^2) sin(theta) from the simulated sigma-, s0' "
            f"and theta: bubble {rb:.3f}, vibrated touchdown (downward) {rv:.3f} (tolerance {tol:g})")
    return text, REPRODUCED if all(good) else PARTLY if any(good) else NOT


def _lowering(results: Files):
    low = read_json(_file(results, "lowering/summary.json"))
    fin, vc = low["finest"], low["predicted_critical_speed"]
    crit, force = fin["criterion_threshold"], fin["force_threshold"]
    if crit is None or force is None:
        return "no threshold measured between the configured lowering speeds", NOT
    agree = abs(force / crit - 1) <= 0.1
    near = all(abs(x / vc - 1) <= 0.1 for x in (crit, force))
    text = (f"at N = {fin['N']}: the simulated criterion |s0'|/sqrt(sigma-/mu) passes 1 at V = {crit:.3f} and the "
            f"floor's concentrated reaction appears at V = {force:.3f} sqrt(g a) (they agree: {agree}); the "
            f"quasi-static prediction is {vc:.3f}: the touchdown moves faster than in the quasi-static line "
            f"(by up to {low['quasi_static_speed_error_below_threshold']:.0%} below the threshold), so the "
            "threshold comes earlier")
    return text, REPRODUCED if agree and near else PARTLY if agree else NOT


def _vibrated(results: Files):
    v = read_json(_file(results, "vibration/summary.json"))
    d, u = v["parts"]["down"], v["parts"]["up"]
    crit = "slack" if d["criterion"] is None else f"{d['criterion']:.2f}"
    text = (f"fast downward motion: touchdown jump {d['jump_deg']:.1f} deg, floor reaction {d['force']:.3f} mu g a, "
            f"criterion {crit} (kinked: {v['down_kinked']}); fast upward motion: jump {u['jump_deg']:.1f} deg, "
            f"reaction {u['force']:.4f}, criterion {u['criterion']:.2f} (no reaction, criterion below 1: "
            f"{v['up_smooth']}); upward, its {_bend(v['up_bend_by_n'], v['up_bend_narrowing'])}: the pick-up "
            f"is {v['up_contact']['call']}; downward, {_bend(v['down_bend_by_n'], v['down_bend_narrowing'])}")
    ok = v["down_kinked"] and v["up_smooth"]
    return text, REPRODUCED if ok and v["up_contact"]["call"] == "smooth" else PARTLY if ok else NOT


CLAIMS = [
    Claim(
        "jump-conditions",
        "II",
        "The kinematic and momentum/energy jump conditions and their "
        "sum-jump forms follow from the balances across a moving shock.",
        "eqs. 1-12 (position_compatibility ... momentum_jump_basis)",
        _audit_sections(["governing"]),
    ),
    Claim(
        "invariant-energy",
        "III",
        "The translation-invariant energy injection E and its forms, "
        "including E = s0'[[sigma]]|[[t]]|^2/4 and the relation to Virga's dissipation.",
        "eqs. 13-29",
        _audit_sections(["invariance"]),
    ),
    Claim(
        "compatibility",
        "IV",
        "Momentum and energy supplies obey E|{t}|^2 = -s0'(P.{t})|[[t]]|^2/2.",
        "compatibility_relation (eq. 30)",
        _audit_claim(["compatibility_relation", "prose:P_orthogonal_without_energy"]),
    ),
    Claim(
        "conserving",
        "V",
        "E = 0 requires continuous tension or tangents; [[sigma]] = 0 is "
        "equivalent to P.{t} = 0; kinks with P = 0 are lariats.",
        "eqs. 31-35",
        _audit_claim(
            [
                "jump_sigma_zero",
                "momentum_projection_zero",
                "prose:jump_sigma_iff_projection",
                "prose:lariat",
            ]
        ),
    ),
    Claim(
        "kinematics",
        "VI",
        "Impact: T1 = T2 + V, s0' = -T1; pick-up: T2 = T1 + V, s0' = -T2 "
        "(and, in the kink-criterion paragraph, s0' = -T2 for impact).",
        "velocity_constraint, shock_speed",
        _audit_claim(
            [
                "prose:impact_kinematics",
                "prose:pickup_kinematics",
                "prose:impact_speed_in_kink_criterion",
            ]
        ),
    ),
    Claim(
        "asymmetry",
        "VI",
        "On a smooth plane a kink is always admissible at impact and never at pick-up unless P vanishes.",
        "compatibility_inequality (eq. 36), Figs. 3b and 4b",
        _audit_claim(
            [
                "compatibility_inequality",
                "prose:impact_always_admissible",
                "prose:pickup_never_admissible",
                "prose:smooth_contact_no_force",
            ]
        ),
    ),
    Claim(
        "admissibility-maps",
        "VI",
        "Admissibility diagrams and maps over tangent angles and speeds.",
        "Figs. 3b, 4b",
        _maps,
    ),
    Claim(
        "catenary",
        "VI",
        "Steady axially moving catenary: sigma = mu T^2 - g.n/kappa < mu T^2 on an arch.",
        "prose of section VI",
        _audit_claim(["prose:steady_catenary_tension", "prose:catenary_arch_sub_wave_speed"]),
    ),
    Claim(
        "kink-criterion",
        "VI",
        "A kink forms at impact iff |s0'| > sqrt(sigma-/mu).",
        "projection_momentum (eq. 37)",
        _audit_claim(["projection_momentum", "prose:kink_criterion"]),
    ),
    Claim(
        "kink-criterion-arches",
        "VI",
        "The criterion always holds for a steady concave-down catenary arch, but need not hold for "
        "transient configurations.",
        "prose of section VI",
        _arches,
    ),
    Claim(
        "clausius-duhem",
        "A",
        "E <= 0 follows from the Clausius-Duhem inequality.",
        "eqs. A1-A3",
        _audit_sections(["clausius_duhem"]),
    ),
    Claim(
        "folded-chain-virga",
        "B",
        "Fold tensions, shock equation and support force agree with Virga (2015) eqs. 6.6-6.7.",
        "eqs. B1-B7",
        _virga,
    ),
    Claim(
        "calkin-march",
        "B",
        "f = 0 conserves energy and reproduces Calkin & March (1989).",
        "v^2 = g x (2l - x)/(l - x)",
        _calkin_march,
    ),
    Claim(
        "free-fall",
        "B",
        "f = 1 is free fall, with support force mu g (l + 3x)/2.",
        "x = g t^2/2",
        _free_fall,
    ),
    Claim(
        "fall-time",
        "B",
        "The fold's motion and the fall time for every f in [0, 1].",
        "shock_governing_equation (eq. B6)",
        _fall_times,
    ),
    Claim(
        "energy-balance",
        "B",
        "The energy lost is that dissipated at the fold, d(KE + PE)/dt = E.",
        "energy_prescription_1 (eq. B2)",
        _energy,
    ),
    Claim(
        "rivlin-kendall",
        "C",
        "The quasi-static inextensible limit recovers Rivlin-Kendall, Gamma = (F/b)(1 - cos theta).",
        "kendall_comparison_equation (eq. C4)",
        _audit_claim(["kendall_comparison_equation", "prose:peel_force_with_inertia"]),
    ),
    Claim(
        "peeling-numerics",
        "C",
        "Peel force with inertia and elasticity, limits and extremes.",
        "appendix C",
        _peel_numbers,
    ),
    Claim(
        "pile-kinematics",
        "D",
        "Textbook models of a string pulled from a pile beg the question of the kinematics: they violate "
        "velocity compatibility.",
        "prose of appendix D",
        _audit_claim(["prose:heap_textbook_lift"]),
    ),
    Claim(
        "bubble-blade-pickup",
        "VI",
        "A blade at the pick-up point can sustain a pick-up kink (the chain bubble, Fig. 5 (b)-(c)).",
        "Fig. 5; prose of section VI",
        _bubble_blade_pickup,
    ),
    Claim(
        "bubble-free-pickup",
        "VI",
        "Once the blade is retracted, the pick-up point becomes smooth.",
        "Fig. 5; prose of section VI",
        _bubble_free_pickup,
    ),
    Claim(
        "bubble-impact",
        "VI",
        "Later, the impact point undergoes a transition from smooth to kinked (Fig. 5 (e)-(f)).",
        "Fig. 5; prose of section VI",
        _bubble_impact,
    ),
    Claim(
        "impact-force",
        "VI",
        "At a kinked impact the surface's reaction is P.N = -(sigma- - mu s0'^2) sin(theta).",
        "projection_momentum (eq. 37)",
        _impact_force,
    ),
    Claim(
        "lowering-threshold",
        "VI",
        "A kink forms at impact iff |s0'| > sqrt(sigma-/mu): a line lowered onto a floor touches down with a "
        "kink only above a critical speed (sqrt(3)/2 sqrt(g h) at a/h = 1 in the quasi-static line).",
        "projection_momentum; the kink criterion",
        _lowering,
    ),
    Claim(
        "vibrated-touchdown",
        "VI",
        "A vibrated pendant chain kinks at touchdown during sufficiently rapid downward motion and picks up "
        "smoothly during upward motion (Gobat & Grosenbaugh).",
        "prose of section VI",
        _vibrated,
    ),
]


def claims(results: Files) -> list[dict]:
    """Each claim of the paper with what was measured and its verdict (``results``: see :data:`CLAIM_FILES`)."""
    out = []
    for c in CLAIMS:
        try:
            measured, verdict = c.measure(results)
        except (OSError, KeyError, ValueError, IndexError, TypeError) as exc:
            measured, verdict = f"result missing ({type(exc).__name__}: {exc})", NOT
        out.append(
            {
                "id": c.id,
                "section": c.section,
                "claim": c.claim,
                "paper": c.paper,
                "measured": measured,
                "verdict": verdict,
            }
        )
    return out


def files_read(expected: dict) -> list[str]:
    """The names (``scene/file``) of every results file the status reads: the claims' and the headlines'."""
    names = set(CLAIM_FILES)
    for h in expected["headlines"]:
        names.add(h["source"].get("json") or h["source"]["csv"])
    return sorted(names)


def run(files: Files, expected_yaml: str | Path, out_json: str | Path, params: dict) -> dict:
    """Headlines and claims, each with its verdict against the expectations, to ``out_json``.
    ``files`` maps each name of :func:`files_read` to its path."""
    start = time.perf_counter()
    expected = load_expected(expected_yaml)
    missing = sorted(set(files_read(expected)) - set(files))
    if missing:
        raise StatusError(f"the status reads {missing}, which were not given")
    data = {"headlines": headlines(files, expected), "claims": claims(files)}
    for c in data["claims"]:
        c["expected"] = expected["claims"].get(c["id"])
        c["ok"] = c["expected"] is not None and VERDICTS.index(c["verdict"]) >= VERDICTS.index(c["expected"])
    data["all_headlines_ok"] = all(h["ok"] for h in data["headlines"])
    data["all_claims_ok"] = all(c["ok"] for c in data["claims"])
    data["counts"] = {
        "claims": len(data["claims"]),
        **{v.replace(" ", "_"): sum(c["verdict"] == v for c in data["claims"]) for v in VERDICTS},
        "headlines": len(data["headlines"]),
        "headlines_ok": sum(h["ok"] for h in data["headlines"]),
    }
    write_json(out_json, data, provenance(params, time.perf_counter() - start))
    return data


def check(status_json: str | Path, expected_yaml: str | Path, results: str | Path) -> int:
    """The CI gate.  Re-reads every headline from ``results`` and re-measures every claim,
    compares them with the expectations and with what ``status_json`` recorded; prints one
    line per item and returns 0 if all pass, 1 if any failed, 2 if a file cannot be read."""
    try:
        expected = load_expected(expected_yaml)
        stored = read_json(status_json)
    except (OSError, ValueError) as exc:
        print(f"cannot check: {exc}")
        return 2
    files = {name: Path(results) / name for name in files_read(expected)}
    problems = []
    stored_heads = {h["id"]: h for h in stored.get("headlines", [])}
    for h in headlines(files, expected):
        old = stored_heads.pop(h["id"], None)
        why = []
        if not h["ok"]:
            why.append(f"value {h['value']!r} misses expected {h['expected']!r} within {h['tolerance']} {h['error']}")
        if old is None:
            why.append("missing from the status page")
        elif old["value"] != h["value"]:
            why.append(f"the status page holds {old['value']!r}: it is stale")
        problems += [f"{h['id']}: {w}" for w in why]
        print(f"{'FAIL ' if why else 'ok   '} headline {h['id']}: {h['value']!r}")
    problems += [f"{hid}: on the status page but not expected" for hid in stored_heads]
    stored_claims = {c["id"]: c for c in stored.get("claims", [])}
    for c in claims(files):
        want, old = expected["claims"].get(c["id"]), stored_claims.pop(c["id"], None)
        why = []
        if want is None:
            why.append("has no expected verdict")
        elif VERDICTS.index(c["verdict"]) < VERDICTS.index(want):
            why.append(f"verdict {c['verdict']!r} is below the expected {want!r}")
        if old is None or old["verdict"] != c["verdict"]:
            why.append(f"the status page says {None if old is None else old['verdict']!r}")
        problems += [f"claim {c['id']}: {w}" for w in why]
        print(f"{'FAIL ' if why else 'ok   '} claim {c['id']}: {c['verdict']}")
    missing = set(expected["claims"]) - {c.id for c in CLAIMS}
    problems += [f"claim {cid}: expected but not measured" for cid in sorted(missing)]
    problems += [f"claim {cid}: on the status page but not measured" for cid in stored_claims]
    for p in problems:
        print(f"FAIL {p}")
    print(f"{len(problems)} problems")
    return 1 if problems else 0
